#include "comfort_command.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "hstdyn/io/comfort_report.hpp"
#include "hstdyn/core/input_error.hpp"
#include "hstdyn/io/timeseries_file.hpp"
#include "hstdyn/sim/channels.hpp"
#include "hstdyn/sweep/output_file.hpp"
#include "hstdyn/sweep/output_path.hpp"
#include "hstdyn/sweep/stop_signals.hpp"

namespace hstdyn::cli {

// The command is written on the sweep layer's output safety and sweeps.
using namespace hstdyn::sweep;

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// The report's first line and a half: how --force recognises a file this command wrote.
constexpr std::string_view kFormat = "hstdyn comfort 1";

std::string report_head() { return "{\n  \"format\": \"" + std::string(kFormat) + "\""; }

}  // namespace

int cmd_comfort(const ComfortOptions& o) {
  const OutputPath out = resolve_output_path(o.out, OutputKind::file);
  OutputFile out_file(out, o.force, [](const fs::path& p) {
    const auto head = file_head(p);
    return head && head->starts_with(report_head());
  }, "a comfort report written by hstdyn comfort");
  const std::vector<std::string> names = timeseries_channels(o.series);
  const auto has = [&](const std::string& c) { return std::find(names.begin(), names.end(), c) != names.end(); };
  // The point's columns: the car body's reference point, or a floor point of the run.
  const bool carbody = o.point == "carbody";
  const auto column = [&](int c) { return carbody ? std::string("carbody_a") + "xyz"[c] : floor_channel(o.point, c); };
  const std::string vertical = column(kZ), lateral_name = column(kY), longitudinal_name = column(kX);
  if (!carbody && !has(vertical)) {
    // The choices: the car body's centre of mass, and the floor points whose vertical channel the
    // series holds.
    std::string points = "carbody";
    for (const std::string& c : names)
      if (c.starts_with("floor_") && c.ends_with("_az") && c.size() > 9)
        points += ", " + shown(c.substr(6, c.size() - 9));
    throw InputError({}, 0, "--point",
                     "'" + shown(o.point) + "' is not a point of this series: expected one of: " + points +
                         (points == "carbody" ? " (the series has no floor channels: hstdyn run writes them with "
                                                "output.channels all or the floor channels)"
                                              : ""));
  }
  if (!has(vertical))
    throw InputError(o.series, 0, vertical,
                     "no such column: expected the " + (carbody ? std::string("car body's") : "floor point's") +
                         " vertical acceleration (m/s^2), as hstdyn run writes it with output.channels " +
                         (carbody ? "default or all" : "all or the floor channels"));
  const bool lateral = has(lateral_name), longitudinal = has(longitudinal_name);
  std::vector<std::string> wanted{vertical};
  if (lateral) wanted.push_back(lateral_name);
  if (longitudinal) wanted.push_back(longitudinal_name);
  const TimeSeriesTable ts = read_timeseries_table(o.series, wanted);
  const double fs = ts.sample_rate;
  const std::size_t n = ts.time.size();
  ComfortSeries series;
  series.az = ts.columns[0];
  if (lateral) series.ay = ts.columns[1];
  if (longitudinal) series.ax = ts.columns[lateral ? 2 : 1];
  series.vertical = vertical;
  series.lateral = lateral_name;
  series.longitudinal = longitudinal_name;
  series.sample_rate = fs;
  series.t0 = ts.time.front();

  ordered_json j;
  j["format"] = kFormat;
  j["timeseries"] = o.series.string();
  j["point"] = o.point;
  j["sample_rate_hz"] = fs;
  j["samples"] = n;
  try {
    j.update(ordered_json::parse(comfort_report_json(series)));
  } catch (const std::invalid_argument& e) {  // too slow a sampling or too short a record
    throw InputError(o.series, 0, "time_s", e.what());
  } catch (const ComfortOverflow& e) {  // values no report can hold
    throw InputError(o.series, 0, e.channel(), e.what());
  }

  const std::string text = j.dump(2) + "\n";
  throw_if_stopped();
  out_file.publish(text);

  const auto& en = j["en12299"];
  std::printf("hstdyn: wrote %s (%zu windows of 5 s at %g Hz)\n", out.target.c_str(), j["windows"].get<std::size_t>(), fs);
  std::printf("  Sperling (GB/T 5599-2019, per band) max: vertical %.3f", j["sperling"]["vertical"]["max"].get<double>());
  if (lateral) std::printf(", lateral %.3f", j["sperling"]["lateral"]["max"].get<double>());
  std::printf("\n");
  if (en["n_mv"].is_null())
    std::printf("  EN 12299 N_MV: not defined (needs a 300 s record)\n");
  else
    std::printf("  EN 12299 N_MV: %.3f\n", en["n_mv"].get<double>());
  return 0;
}

}  // namespace hstdyn::cli

// The hstdyn command: run a scenario, inspect its model, write its track, analyse a time series.
// Exit status: 0 success, 2 bad input (nothing written), 3 solver failure, 1 anything else.

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "hstdyn/analysis/spectral.hpp"
#include "hstdyn/io/input_error.hpp"
#include "hstdyn/io/report.hpp"
#include "hstdyn/io/scenario_io.hpp"
#include "hstdyn/io/sinks.hpp"
#include "hstdyn/io/timeseries_file.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "output_dir.hpp"

namespace fs = std::filesystem;
using namespace hstdyn;

namespace {

int cmd_run(const fs::path& scenario_file, const std::vector<std::string>& sets, const fs::path& out,
            bool force) {
  const Scenario sc = load_scenario(scenario_file, sets);
  cli::StagedDir dir(out, force);  // refuses a non-empty directory before any work
  Simulation sim(sc);              // bad settings found here leave nothing behind either
  const fs::path staging = dir.begin();
  const bool npy = sc.output.format == TimeseriesFormat::npy;
  const std::string series = npy ? "timeseries.npy" : "timeseries.csv";
  std::unique_ptr<SampleSink> file;
  if (npy)
    file = std::make_unique<NpySink>(staging / series);
  else
    file = std::make_unique<CsvSink>(staging / series);
  StatsSink stats;
  TeeSink tee(*file, stats);
  const bool tty = ::isatty(STDERR_FILENO);
  auto progress = [&](double f) {
    if (tty) std::fprintf(stderr, "\rhstdyn: %5.1f %%", 100 * f);
  };
  const RunResult r = sim.run(tee, tty ? std::function<void(double)>(progress) : nullptr);
  if (tty) std::fprintf(stderr, "\r               \r");
  cli::write_file_atomically(staging / "summary.json", run_summary_json(sim, r, stats.stats()));
  cli::write_file_atomically(staging / "scenario.yaml", dump_scenario_yaml(sc));
  dir.commit();

  std::printf("hstdyn: wrote %s/{%s,summary.json,scenario.yaml}\n", out.c_str(), series.c_str());
  std::printf("  %ld samples at %g Hz over %g s, %zu channels; run-in from %.3f s not written\n",
              r.samples, sc.output.sample_rate, r.t_end, sim.channels().size(), r.t_start);
  std::printf("  solver: %ld steps, %ld rhs evaluations; wall %.3f s, real-time factor %.1f\n",
              r.stats.steps, r.stats.rhs_evals, r.wall_seconds, r.real_time_factor);
  std::printf("  contact losses: %ld events, %ld wheel-samples\n", r.contact_losses.events,
              r.contact_losses.samples);
  for (const auto& s : stats.stats())
    if (s.name == "axlebox1_az" || s.name == "wheelset1_az" || s.name == "bogie1_az" ||
        s.name == "carbody_az" || s.name == "bearing1_fz" || s.name == "wheel1_fn")
      std::printf("  %-14s rms %-12.6g max %-12.6g min %-12.6g %s\n", s.name.c_str(), s.rms, s.max,
                  s.min, s.unit.c_str());
  return 0;
}

int cmd_info(const fs::path& scenario_file, const std::vector<std::string>& sets) {
  Scenario sc = load_scenario(scenario_file, sets);
  Simulation sim(sc);
  std::cout << info_json(sim);
  return 0;
}

int cmd_track(const fs::path& scenario_file, const std::vector<std::string>& sets, const fs::path& out) {
  Scenario sc = load_scenario(scenario_file, sets);
  if (!sc.track.enabled)
    throw InputError(sc.source, 0, "track.enabled", "the track is disabled: there is no profile to write");
  Simulation sim(sc);
  const auto [s0, s1] = sim.track_range();
  const auto& lv = sim.track().left_vertical;
  track::write_csv(sim.track(), out, s0, s1, lv.spacing());
  std::printf("hstdyn: wrote %s (%.3f to %.3f m)\n", out.c_str(), s0, s1);
  return 0;
}

int cmd_spectrum(const fs::path& file, const std::string& channel, bool envelope,
                 const std::string& band, std::size_t nperseg, bool use_welch, double segment_s,
                 const fs::path& out) {
  const TimeSeries ts = read_timeseries(file, channel);
  const double fs = ts.sample_rate;
  if (nperseg == 0) nperseg = std::min<std::size_t>(4096, ts.values.size());
  const auto segment = static_cast<std::size_t>(std::llround(segment_s * fs));
  if (segment_s > 0 && (segment < 16 || segment > ts.values.size()))
    throw InputError({}, 0, "--segment-s", "a segment of " + std::to_string(segment_s) + " s is " +
                     std::to_string(segment) + " samples; need 16 to the series' " +
                     std::to_string(ts.values.size()));
  if (use_welch && nperseg > ts.values.size())
    throw InputError({}, 0, "--nperseg", "the segment (" + std::to_string(nperseg) +
                     " samples) is longer than the series (" + std::to_string(ts.values.size()) + ")");
  analysis::Spectrum1D s;
  std::string column;
  if (envelope) {
    double lo = 0, hi = 0;
    char colon = 0;
    std::istringstream in(band);
    if (!(in >> lo >> colon >> hi) || colon != ':' || !(in >> std::ws).eof())
      throw InputError({}, 0, "--band", "expected LO:HI in Hz, e.g. 400:2000, got '" + band + "'");
    if (!(lo > 0 && lo < hi && hi < fs / 2))
      throw InputError({}, 0, "--band", "need 0 < LO < HI < " + std::to_string(fs / 2) +
                       " Hz (half the sample rate), got " + band);
    s = segment_s > 0 ? analysis::averaged_envelope_spectrum(ts.values, fs, lo, hi, segment)
                      : analysis::envelope_spectrum(ts.values, fs, lo, hi);
    column = "squared_envelope_amplitude";
  } else if (use_welch) {
    s = analysis::welch(ts.values, fs, nperseg, nperseg / 2);
    column = "psd";
  } else {
    s = segment_s > 0 ? analysis::averaged_amplitude_spectrum(ts.values, fs, segment)
                      : analysis::amplitude_spectrum(ts.values, fs);
    column = "amplitude";
  }
  std::string text = "frequency_hz," + column + "\n";
  for (std::size_t i = 0; i < s.frequency.size(); ++i) {
    append_number(text, s.frequency[i]);
    text += ',';
    append_number(text, s.value[i]);
    text += '\n';
  }
  cli::write_file_atomically(out, text);
  std::printf("hstdyn: wrote %s (%zu lines)\n", out.c_str(), s.frequency.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hstdyn: dynamics of a high-speed train with a local fault in an axle bearing"};
  app.require_subcommand(1);
  fs::path scenario, out, series;
  std::vector<std::string> sets;
  bool force = false, envelope = false, use_welch = false;
  std::string channel, band;
  std::size_t nperseg = 0;  // 0: 4096 or the whole series if shorter
  double segment_s = 0;     // 0: one spectrum of the whole record

  auto* run = app.add_subcommand("run", "run a scenario and write timeseries.csv (or .npy), summary.json, scenario.yaml");
  run->add_option("scenario", scenario, "scenario file (YAML)")->required();
  run->add_option("--set", sets, "override a scenario key: KEY=VALUE (repeatable)");
  run->add_option("--out", out, "output directory")->required();
  run->add_flag("--force", force, "replace a non-empty output directory");

  auto* info = app.add_subcommand("info", "print the model's masses, static loads, natural frequencies and bearing frequencies as JSON");
  info->add_option("scenario", scenario, "scenario file (YAML)")->required();
  info->add_option("--set", sets, "override a scenario key: KEY=VALUE (repeatable)");

  auto* trk = app.add_subcommand("track", "write the scenario's track irregularity as CSV");
  trk->add_option("scenario", scenario, "scenario file (YAML)")->required();
  trk->add_option("--set", sets, "override a scenario key: KEY=VALUE (repeatable)");
  trk->add_option("--out", out, "output CSV file")->required();

  auto* spec = app.add_subcommand("spectrum", "spectrum of one channel of a timeseries.csv or timeseries.npy");
  spec->add_option("timeseries", series, "timeseries.csv or timeseries.npy written by hstdyn run")->required();
  spec->add_option("--channel", channel, "channel name, e.g. axlebox1_az")->required();
  spec->add_flag("--envelope", envelope, "squared envelope spectrum (needs --band)");
  spec->add_option("--band", band, "demodulation band LO:HI, Hz");
  spec->add_flag("--welch", use_welch, "Welch PSD instead of the amplitude spectrum");
  spec->add_option("--nperseg", nperseg, "Welch segment length (samples; default 4096 or the series)")
      ->check(CLI::PositiveNumber);
  spec->add_option("--segment-s", segment_s,
                   "average the amplitude or envelope spectrum over segments of this length (s), "
                   "overlapping by half")
      ->check(CLI::PositiveNumber);
  spec->add_option("--out", out, "output CSV file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    if (*run) return cmd_run(scenario, sets, out, force);
    if (*info) return cmd_info(scenario, sets);
    if (*trk) return cmd_track(scenario, sets, out);
    if (*spec) {
      if (envelope && band.empty()) throw InputError({}, 0, "--band", "--envelope needs --band LO:HI");
      return cmd_spectrum(series, channel, envelope, band, nperseg, use_welch, segment_s, out);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "hstdyn: error: %s\n", e.what());
    return 2;
  } catch (const SolverError& e) {
    std::fprintf(stderr, "hstdyn: solver failure: %s\n", e.what());
    return 3;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "hstdyn: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hstdyn: error: %s\n", e.what());
    return 1;
  }
  return 1;
}

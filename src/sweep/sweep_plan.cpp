#include "hstdyn/sweep/sweep_plan.hpp"

#include <charconv>
#include <sstream>

#include "hstdyn/core/input_error.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace hstdyn::sweep {

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A CSV field: as it is, or quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string cell(const ordered_json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return csv_field(v.get<std::string>());
  return csv_field(v.dump());
}

const ordered_json& at_or_null(const ordered_json& j, const std::string& key) {
  static const ordered_json null;
  return j.is_object() && j.contains(key) ? j[key] : null;
}

constexpr const char* kLabelColumns[] = {"fault_type", "fault_width_mm", "fault_bearing", "fault_angle_deg",
                                          "speed_kmh", "axle_load_kg"};
constexpr const char* kFeatureColumns[] = {"max_abs", "rms", "kurtosis", "crest_factor"};
constexpr std::pair<const char*, const char*> kLineColumns[] = {{"bpfo", "env_bpfo"}, {"bpfi", "env_bpfi"},
                                                                 {"two_bsf", "env_2bsf"}};

}  // namespace

std::string Shard::command() const {
  return given ? "sweep --shard " + std::to_string(index) + "/" + std::to_string(count) : "sweep";
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  s.given = true;
  const auto number = [&](std::string_view part, std::size_t& out) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), out);
    return !part.empty() && r.ec == std::errc() && r.ptr == part.data() + part.size();
  };
  const std::string_view t(text);
  if (slash == std::string::npos || !number(t.substr(0, slash), s.index) || !number(t.substr(slash + 1), s.count))
    throw InputError({}, 0, "--shard", "expected I/N (shard I of N, I from 0 to N - 1), got '" + shown(text) + "'");
  if (s.count == 0 || s.index >= s.count)
    throw InputError({}, 0, "--shard", "shard " + shown(text) + " does not exist: I/N needs N >= 1 and 0 <= I < N");
  return s;
}

Shard shard_of_command(const std::string& command, const fs::path& dir) {
  if (command == "sweep") return Shard{};
  const std::string prefix = "sweep --shard ";
  if (command.rfind(prefix, 0) != 0)
    throw InputError(dir, 0, "", "is not a sweep's output directory (its marker says '" + command + "')");
  return parse_shard(command.substr(prefix.size()));
}

ordered_json run_head(const Sweep& sweep, const SweepRun& run) {
  ordered_json j;
  j["index"] = run.index;
  j["id"] = run.id;
  ordered_json p = ordered_json::object();
  for (std::size_t k = 0; k < sweep.axis_keys.size(); ++k) p[sweep.axis_keys[k]] = ordered_json::parse(run.parameters[k]);
  j["parameters"] = p;
  j["labels"] = ordered_json::parse(run.labels);
  return j;
}

std::string plan_settings_line(const Sweep& sweep) {
  ordered_json settings;
  settings["axis_keys"] = sweep.axis_keys;
  settings["seed"] = sweep.seed;
  settings["track_seeds"] = sweep.seeds == SweepSeeds::per_run ? "per-run" : "shared";
  const SweepSummarySettings& s = sweep.summary;
  settings["summary"] = {{"channels", s.channels}, {"envelope_band_hz", {s.band_lo, s.band_hi}},
                         {"segment_s", s.segment}, {"search_percent", s.search * 100}};
  settings["runs"] = sweep.size;
  return ordered_json{{"sweep", settings}}.dump() + "\n";
}

std::string plan_run_line(const Sweep& sweep, const SweepRun& run) { return run_head(sweep, run).dump() + "\n"; }

ordered_json plan_settings(const std::string& plan, const fs::path& file) {
  const auto lines = lines_of(plan);
  try {
    if (!lines.empty()) {
      ordered_json j = ordered_json::parse(lines.front());
      if (j.contains("sweep") && j["sweep"].is_object()) return j["sweep"];
    }
  } catch (const nlohmann::json::exception&) {
  }
  throw InputError(file, 1, "", "a damaged plan: the first line is not the sweep's settings");
}

std::vector<std::pair<std::size_t, std::string>> plan_runs(const std::string& plan, const fs::path& file) {
  const auto lines = lines_of(plan);
  std::vector<std::pair<std::size_t, std::string>> runs;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    try {
      const ordered_json j = ordered_json::parse(lines[i]);
      runs.emplace_back(j.at("index").get<std::size_t>(), j.at("id").get<std::string>());
    } catch (const nlohmann::json::exception&) {
      throw InputError(file, static_cast<int>(i + 1), "", "a damaged plan: expected a run's index and id");
    }
  }
  return runs;
}

std::string manifest_text(const std::vector<std::string>& records) {
  std::string text;
  for (const std::string& r : records) text += r + "\n";
  return text;
}

std::string summary_csv(const ordered_json& settings, const std::vector<std::string>& records) {
  const auto keys = settings.at("axis_keys").get<std::vector<std::string>>();
  const auto channels = settings.at("summary").at("channels").get<std::vector<std::string>>();
  std::string text = "index,id,status";
  for (const std::string& k : keys) text += "," + csv_field(k);
  for (const char* l : kLabelColumns) text += std::string(",label_") + l;
  for (const std::string& c : channels) {
    for (const char* f : kFeatureColumns) text += "," + c + "_" + f;
    for (const auto& [line, column] : kLineColumns) text += "," + c + "_" + column;
  }
  text += "\n";
  for (const std::string& line : records) {
    const ordered_json r = ordered_json::parse(line);
    text += r.at("index").dump() + "," + r.at("id").get<std::string>() + "," + r.at("status").get<std::string>();
    for (const std::string& k : keys) text += "," + cell(at_or_null(r.at("parameters"), k));
    for (const char* l : kLabelColumns) text += "," + cell(at_or_null(r.at("labels"), l));
    for (const std::string& c : channels) {
      const ordered_json& f = at_or_null(at_or_null(r, "features"), c);
      for (const char* name : kFeatureColumns) text += "," + cell(at_or_null(f, name));
      for (const auto& [l, column] : kLineColumns) text += "," + cell(at_or_null(at_or_null(f, "envelope"), l));
    }
    text += "\n";
  }
  return text;
}

}  // namespace hstdyn::sweep

#include "hstdyn/sweep/sweep_schema.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "hstdyn/core/input_error.hpp"
#include "hstdyn/sweep/output_marker.hpp"
#include "hstdyn/sweep/stop_signals.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace hstdyn::sweep {

namespace {

enum class Kind { object, string, number, number_or_null, count, int32, strings, numbers, run_id, path };

// A key of a schema: dotted from the root of the document (no schema key holds a dot of its own).
struct Field {
  const char* key;
  Kind kind;
};

// Where a document came from, for messages.
struct Where {
  const fs::path& file;
  int line;          // 0 for a document of several lines
  const char* what;  // "a run's record"
};

constexpr Field kLabelFields[] = {
    {"labels", Kind::object},
    {"labels.fault_type", Kind::string},
    {"labels.fault_width_mm", Kind::number},
    {"labels.fault_bearing", Kind::int32},
    {"labels.fault_angle_deg", Kind::number_or_null},
    {"labels.speed_kmh", Kind::number},
    {"labels.axle_load_kg", Kind::number},
    {"labels.lines_hz", Kind::object},
    {"labels.lines_hz.shaft", Kind::number},
    {"labels.lines_hz.cage", Kind::number},
    {"labels.lines_hz.bpfo", Kind::number},
    {"labels.lines_hz.bpfi", Kind::number},
    {"labels.lines_hz.bsf", Kind::number},
    {"labels.lines_hz.two_bsf", Kind::number},
};
constexpr Field kHeadFields[] = {{"index", Kind::count}, {"id", Kind::run_id}, {"parameters", Kind::object}};
constexpr Field kRecordFields[] = {{"status", Kind::string}, {"message", Kind::string}, {"outputs", Kind::object},
                                   {"outputs.dir", Kind::path}};
constexpr Field kOkRecordFields[] = {{"outputs.timeseries", Kind::path}, {"outputs.summary", Kind::path},
                                     {"features", Kind::object}};
constexpr Field kSettingsFields[] = {
    {"sweep", Kind::object},
    {"sweep.axis_keys", Kind::strings},
    {"sweep.seed", Kind::count},
    {"sweep.track_seeds", Kind::string},
    {"sweep.summary", Kind::object},
    {"sweep.summary.channels", Kind::strings},
    {"sweep.summary.envelope_band_hz", Kind::numbers},
    {"sweep.summary.segment_s", Kind::number},
    {"sweep.summary.search_percent", Kind::number},
    {"sweep.runs", Kind::count},
};
constexpr Field kSummaryFields[] = {{"samples", Kind::count}, {"sample_rate_hz", Kind::number},
                                    {"channels", Kind::object}};
constexpr std::string_view kStatuses[] = {"ok", "failed"};
// "several": a run of a `faults:` list, whose labels hold each defect in `faults`.
constexpr std::string_view kFaultTypes[] = {"none", "outer", "inner", "roller", "several"};
constexpr std::string_view kSeedPolicies[] = {"shared", "per-run"};

const char* expected(Kind k) {
  switch (k) {
    case Kind::object: return "an object";
    case Kind::string: return "a string";
    case Kind::number: return "a number";
    case Kind::number_or_null: return "a number or null";
    case Kind::count: return "an integer >= 0";
    case Kind::int32: return "an integer";
    case Kind::strings: return "an array of strings";
    case Kind::numbers: return "an array of numbers";
    case Kind::run_id: return "a run id (16 hexadecimal digits)";
    case Kind::path: return "a relative path inside the sweep";
  }
  return "";
}

std::string got(const ordered_json& v) {
  if (v.is_null()) return "null";
  if (v.is_string()) return "the string " + v.dump().substr(0, 40);
  if (v.is_number()) return "the number " + v.dump();
  if (v.is_boolean()) return v.dump();
  return std::string(v.is_object() ? "an object" : "an array");
}

bool all_of(const ordered_json& v, bool (ordered_json::*is)() const noexcept) {
  return v.is_array() && std::all_of(v.begin(), v.end(), [is](const ordered_json& x) { return (x.*is)(); });
}

bool is_run_id(const ordered_json& v) {
  if (!v.is_string()) return false;
  const std::string& s = v.get_ref<const std::string&>();
  return s.size() == 16 && std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

bool is_inner_path(const ordered_json& v) {
  if (!v.is_string() || v.get_ref<const std::string&>().empty()) return false;
  const fs::path p(v.get_ref<const std::string&>());
  return p.is_relative() &&
         std::none_of(p.begin(), p.end(), [](const fs::path& c) { return c == ".." || c == "." || c.empty(); });
}

bool is(Kind k, const ordered_json& v) {
  switch (k) {
    case Kind::object: return v.is_object();
    case Kind::string: return v.is_string();
    case Kind::number: return v.is_number();
    case Kind::number_or_null: return v.is_number() || v.is_null();
    case Kind::count: return v.is_number_unsigned();  // a parsed integer >= 0 is unsigned
    case Kind::int32:
      return v.is_number_unsigned() ? v.get<std::uint64_t>() <= INT32_MAX
                                    : v.is_number_integer() && v.get<std::int64_t>() >= INT32_MIN;
    case Kind::strings: return all_of(v, &ordered_json::is_string);
    case Kind::numbers: return all_of(v, &ordered_json::is_number);
    case Kind::run_id: return is_run_id(v);
    case Kind::path: return is_inner_path(v);
  }
  return false;
}

[[noreturn]] void damaged(const Where& w, const std::string& key, const std::string& what) {
  throw InputError(w.file, w.line, key, what + " (" + w.what + ": the file is damaged)");
}

// The value at a dotted key, or null when an object on the way lacks it.
const ordered_json* find(const ordered_json& root, std::string_view key) {
  const ordered_json* cur = &root;
  for (std::size_t a = 0;;) {
    const std::size_t b = key.find('.', a);
    const std::string part(key.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a));
    if (!cur->is_object()) return nullptr;
    const auto it = cur->find(part);
    if (it == cur->end()) return nullptr;
    cur = &*it;
    if (b == std::string_view::npos) return cur;
    a = b + 1;
  }
}

template <std::size_t N>
void check(const ordered_json& root, const Field (&fields)[N], const Where& w) {
  for (const Field& f : fields) {
    const ordered_json* v = find(root, f.key);
    if (v == nullptr) damaged(w, f.key, std::string("missing: expected ") + expected(f.kind));
    if (!is(f.kind, *v)) damaged(w, f.key, std::string("expected ") + expected(f.kind) + ", got " + got(*v));
  }
}

template <std::size_t N>
void check_choice(const ordered_json& root, const char* key, const std::string_view (&choices)[N], const Where& w) {
  const std::string& v = find(root, key)->get_ref<const std::string&>();
  if (std::find(std::begin(choices), std::end(choices), v) != std::end(choices)) return;
  std::string list;
  for (std::string_view c : choices) list += (list.empty() ? "" : ", ") + std::string(c);
  damaged(w, key, "expected one of " + list + ", got " + find(root, key)->dump().substr(0, 40));
}

// `text` parsed as one JSON object. A syntax error is placed at its line (in a document of several
// lines) and column.
ordered_json parse(const std::string& text, Where w) {
  ordered_json j;
  try {
    j = ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) damaged(w, "", "empty: expected a JSON object");
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const std::size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
    const std::size_t column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
    if (w.line == 0) w.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    damaged(w, "", "not valid JSON at column " + std::to_string(column));
  } catch (const nlohmann::json::exception&) {
    damaged(w, "", "not valid JSON (a number out of range)");
  }
  if (!j.is_object()) damaged(w, "", "expected a JSON object, got " + got(j));
  return j;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, "", std::string("cannot be read: ") + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(file, 0, "", "cannot be read");
  return s.str();
}

void check_labels(const ordered_json& j, const Where& w) {
  check(j, kLabelFields, w);
  check_choice(j, "labels.fault_type", kFaultTypes, w);
}

// A run's record, as run.json and the manifest hold it.
void check_record(const ordered_json& j, const Where& w) {
  check(j, kHeadFields, w);
  check_labels(j, w);
  check(j, kRecordFields, w);
  check_choice(j, "status", kStatuses, w);
  if (j["status"] == "ok") check(j, kOkRecordFields, w);
}

void check_is_run(const ordered_json& j, const PlannedRun& run, const Where& w) {
  if (j["index"].get<std::uint64_t>() != run.index)
    damaged(w, "index", "is " + j["index"].dump() + ", not " + std::to_string(run.index) + ", the index of run " +
                            run.id + " in the plan");
  if (j["id"] != run.id)
    damaged(w, "id", "is " + j["id"].dump() + ", not \"" + run.id + "\", the id of run " +
                         std::to_string(run.index) + " in the plan");
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

Plan checked_plan(const std::string& text, const fs::path& file) {
  const std::vector<std::string> lines = lines_of(text);
  Plan plan;
  if (lines.empty()) damaged({file, 1, "the plan's settings"}, "", "empty: expected the sweep's settings");
  plan.settings = parse(lines[0], {file, 1, "the plan's settings"});
  check(plan.settings, kSettingsFields, {file, 1, "the plan's settings"});
  check_choice(plan.settings, "sweep.track_seeds", kSeedPolicies, {file, 1, "the plan's settings"});
  plan.settings = ordered_json(plan.settings["sweep"]);
  std::unordered_set<std::string> ids;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    throw_if_stopped();  // a plan of a million runs takes seconds to check
    const Where w{file, static_cast<int>(k + 1), "a run of the plan"};
    const ordered_json j = parse(lines[k], w);
    check(j, kHeadFields, w);
    check_labels(j, w);
    const PlannedRun run{k - 1, j["id"].get<std::string>()};
    if (j["index"].get<std::uint64_t>() != run.index)
      damaged(w, "index", "is " + j["index"].dump() + ", expected " + std::to_string(run.index) +
                              ": the plan lists its runs in order");
    if (!ids.insert(run.id).second) damaged(w, "id", "run " + run.id + " is listed twice");
    plan.runs.push_back(run);
  }
  if (plan.settings["runs"].get<std::uint64_t>() != plan.runs.size())
    damaged({file, 1, "the plan's settings"}, "sweep.runs",
            "says " + plan.settings["runs"].dump() + " runs, the plan lists " + std::to_string(plan.runs.size()));
  return plan;
}

std::string checked_run_record(const fs::path& run_dir, const PlannedRun& run) {
  const fs::path file = run_dir / "run.json";
  std::string text = read_text(file);
  const Where w{file, 1, "a run's record"};
  const std::size_t eol = text.find('\n');
  if (eol != std::string::npos && text.find_first_not_of(" \t\r\n", eol) != std::string::npos)
    damaged({file, 2, "a run's record"}, "", "expected the record on one line, and nothing after it");
  text.resize(std::min(text.size(), eol));
  const ordered_json j = parse(text, w);
  check_record(j, w);
  check_is_run(j, run, w);
  return text;
}

std::vector<ordered_json> checked_manifest(const fs::path& file, const Plan& plan) {
  const std::vector<std::string> lines = lines_of(read_text(file));
  std::vector<ordered_json> records;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    throw_if_stopped();
    const Where w{file, static_cast<int>(k + 1), "a run's record"};
    ordered_json j = parse(lines[k], w);
    check_record(j, w);
    const std::uint64_t index = j["index"].get<std::uint64_t>();
    if (index >= plan.runs.size())
      damaged(w, "index", "is " + std::to_string(index) + ", but the plan has " + std::to_string(plan.runs.size()) + " runs");
    if (!records.empty() && index <= records.back()["index"].get<std::uint64_t>())
      damaged(w, "index", "is " + std::to_string(index) + ", after run " + records.back()["index"].dump() +
                              ": the manifest lists the runs in increasing index");
    check_is_run(j, plan.runs[index], w);
    records.push_back(std::move(j));
  }
  return records;
}

RunSummary checked_run_summary(const fs::path& file, const std::vector<std::string>& channels,
                               const std::string& channel_option) {
  const Where w{file, 0, "a run's summary"};
  const ordered_json j = parse(read_text(file), w);
  check(j, kSummaryFields, w);
  RunSummary s;
  s.samples = j["samples"].get<std::uint64_t>();
  s.sample_rate = j["sample_rate_hz"].get<double>();
  if (!(s.sample_rate > 0)) damaged(w, "sample_rate_hz", "expected a rate > 0, got " + j["sample_rate_hz"].dump());
  const ordered_json& recorded = j["channels"];
  for (const std::string& c : channels) {
    const auto it = recorded.find(c);
    if (it == recorded.end()) {
      if (channel_option.empty()) damaged(w, "channels." + c, "missing: expected the statistics of a channel the sweep summarises");
      std::vector<std::string> names;
      for (const auto& [name, _] : recorded.items()) names.push_back(name);
      throw InputError({}, 0, channel_option, "'" + c + "' is not a channel of the run in " + file.parent_path().string() +
                                                  " (it has " + first_entries(names) + ")");
    }
    if (!it->is_object()) damaged(w, "channels." + c, "expected an object, got " + got(*it));
    const auto unit = it->find("unit");
    if (unit == it->end()) damaged(w, "channels." + c + ".unit", "missing: expected a string");
    if (!unit->is_string()) damaged(w, "channels." + c + ".unit", "expected a string, got " + got(*unit));
    s.units.push_back(unit->get<std::string>());
  }
  return s;
}

}  // namespace hstdyn::sweep

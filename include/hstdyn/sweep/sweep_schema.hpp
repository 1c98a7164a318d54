#pragma once
// The JSON files of a sweep as export, merge and --resume read them back from disk: plan.jsonl,
// runs/<id>/run.json (a manifest line), manifest.jsonl and a run's summary.json. Each is checked
// against its schema (every key its readers use, of its type; a run's index and id those the plan
// gives it) before anything is taken from it, so that a damaged file is an InputError naming the
// file, the line and the key, never a crash or a library's message. A stop signal ends the reading
// (RunStopped) at the next line.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace hstdyn::sweep {

/// A run as the plan lists it.
struct PlannedRun {
  std::size_t index;
  std::string id;
};

struct Plan {
  nlohmann::ordered_json settings;  ///< the first line's "sweep" object
  std::vector<PlannedRun> runs;     ///< run k on line k + 2
};

/// plan.jsonl's text (read from `file`), checked line by line.
Plan checked_plan(const std::string& text, const std::filesystem::path& file);

/// runs/<id>/run.json of run `run`, checked: the record, one line without its newline.
std::string checked_run_record(const std::filesystem::path& run_dir, const PlannedRun& run);

/// manifest.jsonl's records, each checked and each a run of `plan`, in increasing index.
std::vector<nlohmann::ordered_json> checked_manifest(const std::filesystem::path& file, const Plan& plan);

/// What export takes from a successful run's summary.json.
struct RunSummary {
  std::uint64_t samples = 0;
  double sample_rate = 0;          ///< Hz
  std::vector<std::string> units;  ///< of the channels asked for, in that order
};

/// A run's summary.json, checked; `channel_option` names the option that chose `channels` (a
/// channel the run lacks is refused against it), empty when they are the sweep's own.
RunSummary checked_run_summary(const std::filesystem::path& file, const std::vector<std::string>& channels,
                               const std::string& channel_option);

}  // namespace hstdyn::sweep

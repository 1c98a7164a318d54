#pragma once
// The text files of a sweep's directory: plan.jsonl (what will run), manifest.jsonl and summary.csv
// (what ran), built from the runs' run.json records in run-list order, so that a sweep, its
// resumption and the merge of its shards write the same bytes (docs/sweeps.md).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hstdyn/io/sweep.hpp"

namespace hstdyn::sweep {

/// A shard: the runs whose index is `index` modulo `count` (Slurm's array task and task count).
struct Shard {
  std::size_t index = 0, count = 1;
  bool given = false;
  bool has(std::size_t run) const { return run % count == index; }
  std::string command() const;  ///< "sweep" or "sweep --shard I/N": the marker's command
};

/// Parses "I/N" (0 ≤ I < N); throws InputError naming --shard.
Shard parse_shard(const std::string& text);
/// The shard a marker's command names; throws InputError naming `dir` if it is not a sweep's.
Shard shard_of_command(const std::string& command, const std::filesystem::path& dir);

/// A run's index, id, parameters (by axis key) and labels: the head of its plan line and its record.
nlohmann::ordered_json run_head(const Sweep& sweep, const SweepRun& run);

/// plan.jsonl is a first line with the sweep's settings, then a line per run (index, id, parameters,
/// labels): these two, each with its newline, so that the plan is written as its runs are made.
std::string plan_settings_line(const Sweep& sweep);
std::string plan_run_line(const Sweep& sweep, const SweepRun& run);

/// The settings line of a plan.jsonl, parsed; throws InputError naming `file` if it is damaged.
nlohmann::ordered_json plan_settings(const std::string& plan, const std::filesystem::path& file);
/// The runs (index, id) a plan.jsonl lists.
std::vector<std::pair<std::size_t, std::string>> plan_runs(const std::string& plan, const std::filesystem::path& file);

/// manifest.jsonl and summary.csv of the records (run.json lines, in run-list order).
std::string manifest_text(const std::vector<std::string>& records);
std::string summary_csv(const nlohmann::ordered_json& settings, const std::vector<std::string>& records);

}  // namespace hstdyn::sweep

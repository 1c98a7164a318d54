#pragma once
// Running a sweep's runs on a pool of worker threads, each run isolated: its own Simulation (over a
// track shared with the runs that can share it), its own output directory published atomically, and
// a failure (a solver failure, a combination the engine refuses) recorded in that run's run.json
// while the sweep goes on.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hstdyn/io/sweep.hpp"
#include "hstdyn/sweep/output_path.hpp"

namespace hstdyn::sweep {

struct SweepProgress {
  std::size_t done = 0, failed = 0, total = 0;
};

/// The tracks the runs of a sweep share: runs whose track settings, curve, run-in and trailing wheel
/// agree share one, over the union of their ranges in the whole sweep (not only in this shard or
/// this resumption), so that a run sees the same spline whichever runs share its process. Gathered
/// run by run as the sweep is planned.
class SweepTracks {
 public:
  /// Adds a run, the next in index order.
  void add(const SweepRun& run);
  /// The track group of run `index`, and the number of groups.
  std::size_t group(std::size_t index) const { return group_[index]; }
  std::size_t groups() const { return ranges_.size(); }
  std::pair<double, double> range(std::size_t group) const { return ranges_[group]; }

 private:
  std::map<std::string, std::size_t> by_key_;
  std::vector<std::pair<double, double>> ranges_;
  std::vector<std::uint32_t> group_;
};

/// Runs `todo` (run indices) into runs_dir/<id>/ with `jobs` threads, each run made from the sweep
/// again (Sweep::run) and checked to be the one planned, with id ids[index]. Returns how many
/// failed. Throws RunStopped when a stop signal arrives (the runs under way are discarded), and
/// rethrows the first error that is neither a solver failure nor bad input (a full disk, say).
std::size_t run_sweep(const Sweep& sweep, const std::vector<std::size_t>& todo, const std::vector<std::string>& ids,
                      const SweepTracks& tracks, const std::filesystem::path& runs_dir, int jobs);

/// The output path of run `id` in runs_dir: its directory, claimed and published as a run's.
OutputPath run_path(const std::filesystem::path& runs_dir, const std::string& id);

}  // namespace hstdyn::sweep

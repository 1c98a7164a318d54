#pragma once
// A sweep's output directory. Unlike a run's, it is filled in place over hours, so only its start is
// staged: it is claimed (the lock beside it), built with its plan and marker beside the target and
// renamed in, then filled run by run, each run published atomically into runs/<id>/ (output_dir.hpp).
// A sweep killed at any moment leaves no directory, or one with its marker and complete runs only;
// --resume completes it (or starts it). manifest.jsonl and summary.csv are written last.
// A merge, which takes minutes rather than hours, is staged whole (`Staging::whole`): built beside the
// target and published at finish(), replacing an earlier output under --force only then, so that a
// merge that fails or is stopped leaves the earlier output as it was.
//
//   DIR/.hstdyn-output   marker: command "sweep" (or "sweep --shard I/N"), the files, "d runs"
//   DIR/sweep.yaml       the sweep file's bytes
//   DIR/plan.jsonl       every run of the sweep: index, id, parameters
//   DIR/runs/<id>/       a run's outputs, and run.json (its manifest line)
//   DIR/manifest.jsonl   DIR/summary.csv   (at the end)

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hstdyn/sweep/output_lock.hpp"
#include "hstdyn/sweep/output_path.hpp"

namespace hstdyn::sweep {

class SweepDir {
 public:
  enum class Staging { start, whole };
  /// Claims `out` and makes it ready: creates it (absent or empty, also with `resume`), resumes it (`resume`: an
  /// unfinished or finished sweep of the same `command`, sweep file and plan), or replaces it
  /// (`force`: hstdyn's own output holding nothing else). Anything else is an InputError naming the
  /// option, and nothing changes.
  SweepDir(OutputPath out, std::string command, const std::string& sweep_text, const std::string& plan_text,
           bool resume, bool force, Staging staging = Staging::start);
  SweepDir(const SweepDir&) = delete;
  SweepDir& operator=(const SweepDir&) = delete;

  /// Where the sweep is being built: the target, or (staged whole, until finish()) its staging directory.
  const std::filesystem::path& path() const { return at_; }
  std::filesystem::path runs() const { return at_ / "runs"; }
  const OutputPath& out() const { return out_; }

  /// Publishes manifest.jsonl and summary.csv (both synced, then renamed into place) and the final
  /// marker; staged whole, then publishes the directory as the target.
  void finish(const std::string& manifest, const std::string& summary_csv);

 private:
  void create(const std::string& sweep_text, const std::string& plan_text);
  OutputPath out_;
  std::string command_;
  Staging staging_;
  OutputLock lock_;
  std::filesystem::path at_;
};

/// Writes each (name, content) to dir/name through a hidden name, synced, then renames them all in;
/// if a write fails, removes the hidden files and throws.
void publish_in(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string_view>>& files);

}  // namespace hstdyn::sweep

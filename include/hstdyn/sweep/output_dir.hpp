#pragma once
// Output directories that are never half-written and never replace what hstdyn did not write.
//
// The target is claimed with a lock (output_lock.hpp) and checked: absent, an empty directory, or,
// with --force, hstdyn's own earlier output, holding exactly what its marker lists. The files are
// written into a staging directory beside it, synced, and published by one rename (an exchange,
// when an earlier output is replaced), after the target is checked again: a directory that appeared
// or changed during the run is never overwritten.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hstdyn/sweep/output_lock.hpp"
#include "hstdyn/sweep/output_marker.hpp"
#include "hstdyn/sweep/output_path.hpp"

namespace hstdyn::sweep {

class OutputDir {
 public:
  /// Claims `out` for `command`, which will write the files `planned` (names in the directory).
  /// Throws InputError naming the option when the target may not be written; nothing changes.
  OutputDir(OutputPath out, bool force, std::string command, std::vector<std::string> planned);
  /// Unless published: removes the staging directory. Then releases the claim.
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Creates the staging directory (after removing one that a killed run left) and returns it.
  const std::filesystem::path& begin();
  /// Writes the marker, syncs, checks the target again and publishes the staging directory as it.
  void publish();

 private:
  enum class State { absent, empty, ours, refused };
  /// The target's state; `refused` with the reason in `why`.
  State inspect(std::string& why, std::optional<Marker>& marker) const;
  void refuse_unless_writable(bool during_run) const;

  OutputPath out_;
  bool force_;
  std::string command_;
  std::vector<std::string> planned_;
  OutputLock lock_;
  std::filesystem::path staging_;
  bool published_ = false;
};

/// Publishes the directory `staging` as `out.target`, which the caller (holding its claim) has just
/// found absent, an empty directory (`empty`), or hstdyn's earlier output described by `old`: that one
/// is replaced atomically where the filesystem can exchange, then removed. 0, or -1 with errno set
/// (EEXIST or ENOTEMPTY: the target changed meanwhile, and nothing was replaced).
int publish_directory(const std::filesystem::path& staging, const OutputPath& out, const std::optional<Marker>& old,
                      bool empty);

}  // namespace hstdyn::sweep

#pragma once
// Single-file outputs (`hstdyn track`, `hstdyn spectrum`): an existing file is refused unless
// --force, which replaces only a file that the same command wrote, recognised by its first line.
// The file is claimed with a lock beside it, written beside it, synced and renamed into place.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "hstdyn/sweep/output_lock.hpp"
#include "hstdyn/sweep/output_path.hpp"

namespace hstdyn::sweep {

/// The first 4 KiB of a regular file (all of a shorter one); none if it cannot be read as one.
std::optional<std::string> file_head(const std::filesystem::path& file);

/// The first line of a regular file (at most 4 KiB of it); none if it cannot be read as one.
std::optional<std::string> first_line(const std::filesystem::path& file);

class OutputFile {
 public:
  /// `ours(existing)` says whether an existing file is this command's output; `what` names such a
  /// file in messages ("a track profile written by hstdyn track"). Throws InputError naming the
  /// option when the target may not be written; nothing changes.
  OutputFile(OutputPath out, bool force, std::function<bool(const std::filesystem::path&)> ours, std::string what);
  /// Unless published: removes the staging file.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// The staging file beside the target, for a writer of its own (a stale one removed).
  const std::filesystem::path& begin();
  /// Syncs the staging file and publishes it, after checking the target again.
  void publish_staged();
  /// Writes `content` and publishes it.
  void publish(std::string_view content);

 private:
  void refuse_unless_writable(bool during_run) const;
  OutputPath out_;
  bool force_;
  std::function<bool(const std::filesystem::path&)> ours_;
  std::string what_;
  OutputLock lock_;
  std::filesystem::path staging_;
  bool published_ = false;
};

}  // namespace hstdyn::sweep

#pragma once
// Clearing that never follows a symbolic link (docs/outputs.md). Every directory on the way to what
// is removed is opened from the root one component at a time, each relative to the one above it,
// held open, with O_NOFOLLOW | O_DIRECTORY, and every removal is an unlinkat relative to the
// directory that holds the entry: no component of a removed path can be a link, not even one swapped
// in while the clearing runs. hstdyn writes no links, so a link where its file or directory should
// be is not its own: it is left where it is (the link, and what it points to) and named.

#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hstdyn::sweep {

class SafeDir {
 public:
  /// The directory at the absolute `path`, reached without following a link; none (errno set:
  /// ENOTDIR where a component is a link or a file, ENOENT where one is missing) otherwise.
  static std::optional<SafeDir> open(const std::filesystem::path& path);
  /// The directory at `rel` below this one (itself if `rel` is empty), reached the same way.
  std::optional<SafeDir> open_sub(const std::filesystem::path& rel) const;

  SafeDir(SafeDir&& other) noexcept;
  SafeDir& operator=(SafeDir&& other) noexcept;
  SafeDir(const SafeDir&) = delete;
  SafeDir& operator=(const SafeDir&) = delete;
  ~SafeDir();

  /// The entry `name` (one component) as lstat(2) sees it; none if there is none.
  std::optional<struct stat> stat(const std::string& name) const;
  /// The names it holds, sorted, without "." and "..".
  std::vector<std::string> names() const;
  /// The bytes of `name` when it is a regular file of at most `limit` bytes; none otherwise.
  std::optional<std::string> read(const std::string& name, std::uintmax_t limit) const;
  /// Unlinks `name` when it is a regular file (of `bytes` bytes, when given). True if removed.
  bool remove_file(const std::string& name, std::optional<std::uintmax_t> bytes = std::nullopt) const;
  /// Removes `name` when it is an empty directory (errno set otherwise). True if removed.
  bool remove_dir(const std::string& name) const;
  /// What remains below it, for messages: each leaf a relative path, a link or an oddity said so.
  std::vector<std::string> remaining(const std::string& prefix = {}) const;
  int fd() const { return fd_; }

 private:
  explicit SafeDir(int fd) : fd_(fd) {}
  int fd_ = -1;
};

/// Removes the regular file at the absolute `file`, reached as above. True if it was removed.
bool remove_file_at(const std::filesystem::path& file);

/// What messages say of a link where hstdyn's file or directory should be.
inline constexpr const char* kLinkNote = " (a symbolic link: hstdyn never clears through one)";

/// kLinkNote, " (not a regular file)", or "" for a regular file or a directory: what an entry
/// hstdyn leaves is, for messages.
std::string entry_note(const struct stat& st);

}  // namespace hstdyn::sweep

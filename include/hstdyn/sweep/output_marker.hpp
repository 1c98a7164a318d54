#pragma once
// The marker file `.hstdyn-output` in every output directory: what hstdyn wrote there, each file
// with its size. A directory is replaced only when it holds exactly what its marker lists
// (docs/outputs.md).
//
// Format, one entry a line after the first two:
//   hstdyn-output 1
//   command <command>
//   <bytes> <path relative to the directory>     (bytes "-": any size, for a staging directory)
//   d <path>      a directory of outputs, each with a marker of its own (a sweep's runs/): it may
//                 also hold what a killed run left, a staging directory or a lock file

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hstdyn::sweep {

inline constexpr const char* kMarkerName = ".hstdyn-output";
inline constexpr const char* kMarkerPartial = ".hstdyn-output.partial";  // a marker being replaced

struct MarkerEntry {
  std::string path;                       ///< relative to the directory
  std::optional<std::uintmax_t> bytes;    ///< none: any size
  bool outputs = false;                   ///< a directory of marked output directories
};

struct Marker {
  std::string command;
  std::vector<MarkerEntry> entries;
};

/// Writes `dir`'s marker listing `entries` (synced).
void write_marker(const std::filesystem::path& dir, const Marker& m);

/// Every regular file under `dir` but the marker, with its size, in path order.
std::vector<MarkerEntry> list_files(const std::filesystem::path& dir);

/// `dir`'s marker; none if it has none; also none (and `damaged` set) if it cannot be read as one.
std::optional<Marker> read_marker(const std::filesystem::path& dir, bool* damaged = nullptr);

/// What under `dir` the marker does not account for: a file not listed, or not of its listed size,
/// a symlink, a device, a directory holding nothing listed. Relative paths, each with why.
std::vector<std::string> unlisted_entries(const std::filesystem::path& dir, const Marker& m);

/// What a directory of outputs (MarkerEntry::outputs) holds that is not a marked output directory
/// holding exactly its marker's files, a staging directory of a killed run, or its lock file.
std::vector<std::string> unlisted_outputs(const std::filesystem::path& dir);

/// "a, b, c and 5 more": the first entries of a list, for messages.
std::string first_entries(const std::vector<std::string>& entries);

/// Removes the listed files that are still regular files of their listed size, in each directory of
/// outputs (MarkerEntry::outputs) every marked output directory, staging directory of a killed run
/// and lock file, the directories they leave empty, the marker and `dir` itself; never through a
/// symbolic link (safe_remove.hpp). Returns what it left because something else is there, each a
/// path relative to `dir` (a link or an oddity said so): empty when `dir` is gone.
std::vector<std::string> remove_listed(const std::filesystem::path& dir, const Marker& m);

/// Clears a staging directory a killed process left at `dir`, as remove_listed does with its
/// marker's list (`planned` where it has none), if it holds nothing else; otherwise touches nothing.
/// Returns why it was left ("is not a directory ...", "holds ..."); none when `dir` is gone.
std::optional<std::string> clear_staging(const std::filesystem::path& dir, const Marker& planned);

}  // namespace hstdyn::sweep

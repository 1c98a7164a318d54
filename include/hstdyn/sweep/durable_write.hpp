#pragma once
// Writes that survive a power loss in order: a file's data reaches the disk before the rename that
// publishes it, and the rename before the command reports success.

#include <filesystem>
#include <string>
#include <string_view>

namespace hstdyn::sweep {

/// Creates (or truncates) `file`, writes `content`, flushes it to the disk and closes it; throws
/// std::runtime_error naming the file.
void write_synced(const std::filesystem::path& file, std::string_view content);

/// Copies `from` to a new file `to` (not replacing one), flushes it to the disk and closes it; throws
/// std::runtime_error naming the file that failed and why (ENOSPC, not a short write's EIO).
void copy_synced(const std::filesystem::path& from, const std::filesystem::path& to);

/// Flushes a file another writer made (an HDF5 file) to the disk.
void sync_file(const std::filesystem::path& file);

/// The bytes of a file hstdyn wrote (empty if it cannot be read).
std::string read_bytes(const std::filesystem::path& file);

/// Flushes a directory's entries (a rename or creation inside it) to the disk.
void sync_directory(const std::filesystem::path& dir);

}  // namespace hstdyn::sweep

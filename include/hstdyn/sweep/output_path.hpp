#pragma once
// Where an output goes, settled before anything runs: the path made absolute and resolved through
// symlinks, and refused when it could never be written safely (docs/outputs.md).

#include <filesystem>
#include <string>
#include <string_view>

namespace hstdyn::sweep {

enum class OutputKind { directory, file };

struct OutputPath {
  std::string option;             ///< the option that named it, for messages ("--out")
  std::filesystem::path target;   ///< absolute, symlinks resolved, no trailing separator
  std::filesystem::path parent;   ///< the directory that holds it; exists and is writable
  std::string name;               ///< the target's file name

  /// A hidden name of hstdyn's beside the target: "." + name + ".hstdyn-" + what.
  std::filesystem::path beside(std::string_view what) const;
};

/// Resolves `raw` and refuses (InputError naming `option`, nothing created) an empty path, one too
/// long, the root, the working directory or one of its ancestors, a home directory or one of its
/// ancestors, a missing or unwritable parent, a dangling symlink, and an existing entry of the wrong
/// kind (a file where a directory goes, a directory or a device where a file goes).
OutputPath resolve_output_path(const std::string& raw, OutputKind kind, const std::string& option = "--out");

}  // namespace hstdyn::sweep

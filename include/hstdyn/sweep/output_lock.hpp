#pragma once
// The claim on an output: an exclusive flock on a lock file beside the target, held from the first
// check of the target to its publication. A second hstdyn writing the same target fails at once; a
// claim left by a killed process is released by the kernel with its descriptor, so no process id is
// ever guessed at (which would be wrong on a cluster's shared filesystem).

#include <filesystem>

#include "hstdyn/sweep/output_path.hpp"

namespace hstdyn::sweep {

class OutputLock {
 public:
  /// Takes the lock or throws InputError naming the option: busy, or the lock file cannot be made.
  explicit OutputLock(const OutputPath& out);
  /// Removes the lock file while still holding it, then releases it.
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace hstdyn::sweep

#include "hstdyn/sweep/output_lock.hpp"

#include <cerrno>
#include <cstring>
#include <optional>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hstdyn/core/input_error.hpp"
#include "hstdyn/sweep/safe_remove.hpp"

namespace hstdyn::sweep {

OutputLock::OutputLock(const OutputPath& out) : path_(out.beside("lock")) {
  const auto refuse = [&](const std::string& what) {
    return InputError({}, 0, out.option, "'" + out.target.string() + "' " + what);
  };
  // A holder removes the file before it lets go: whoever locked a file that is no longer the one at
  // the path locked a stale inode, and tries again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0)
      throw refuse("cannot be claimed: cannot create the lock file '" + path_.string() + "' (" +
                   std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      ::close(fd_);
      fd_ = -1;
      if (e == EWOULDBLOCK)
        throw refuse("is being written by another hstdyn now (it holds '" + path_.string() +
                     "'); wait for it to finish or choose another " + out.option);
      throw refuse("cannot be claimed: cannot lock '" + path_.string() + "' (" + std::strerror(e) + ")");
    }
    struct stat held {}, named {};
    if (::fstat(fd_, &held) == 0 && ::lstat(path_.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino)
      return;
    ::close(fd_);
    fd_ = -1;
  }
  throw refuse("cannot be claimed: its lock file keeps changing");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  // Only the file this claim holds, reached without a link: not one that replaced it at the path.
  struct stat held {};
  const std::optional<SafeDir> parent = SafeDir::open(path_.parent_path());
  const std::string name = path_.filename().string();
  if (parent && ::fstat(fd_, &held) == 0) {
    const std::optional<struct stat> named = parent->stat(name);
    if (named && named->st_dev == held.st_dev && named->st_ino == held.st_ino) ::unlinkat(parent->fd(), name.c_str(), 0);
  }
  ::close(fd_);
}

}  // namespace hstdyn::sweep

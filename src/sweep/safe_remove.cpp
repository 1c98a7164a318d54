#include "hstdyn/sweep/safe_remove.hpp"

#include <algorithm>
#include <cerrno>

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace hstdyn::sweep {

namespace {

// O_PATH: a directory on the way needs only search permission, and serves as the *at calls' base.
constexpr int kDirFlags = O_PATH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC;

bool one_component(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos;
}

}  // namespace

std::optional<SafeDir> SafeDir::open(const fs::path& path) {
  if (!path.is_absolute()) {
    errno = EINVAL;
    return std::nullopt;
  }
  std::optional<SafeDir> d(SafeDir(::open("/", kDirFlags)));
  if (d->fd_ < 0) return std::nullopt;
  return d->open_sub(path.relative_path());
}

std::optional<SafeDir> SafeDir::open_sub(const fs::path& rel) const {
  int fd = ::openat(fd_, ".", kDirFlags);
  for (const fs::path& part : rel) {
    if (fd < 0) break;
    const std::string name = part.string();
    if (name.empty()) continue;  // a trailing separator
    if (!one_component(name)) {
      ::close(fd);
      errno = EINVAL;
      return std::nullopt;
    }
    const int next = ::openat(fd, name.c_str(), kDirFlags);
    const int e = errno;
    ::close(fd);
    errno = e;
    fd = next;
  }
  if (fd < 0) return std::nullopt;
  return SafeDir(fd);
}

SafeDir::SafeDir(SafeDir&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

SafeDir& SafeDir::operator=(SafeDir&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

SafeDir::~SafeDir() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<struct stat> SafeDir::stat(const std::string& name) const {
  struct stat st {};
  if (!one_component(name) || ::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return std::nullopt;
  return st;
}

std::vector<std::string> SafeDir::names() const {
  std::vector<std::string> out;
  const int fd = ::openat(fd_, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return out;
  DIR* d = ::fdopendir(fd);
  if (d == nullptr) {
    ::close(fd);
    return out;
  }
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != "..") out.push_back(n);
  }
  ::closedir(d);
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::string> SafeDir::read(const std::string& name, std::uintmax_t limit) const {
  if (!one_component(name)) return std::nullopt;
  const int fd = ::openat(fd_, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  std::optional<std::string> text;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) <= limit) {
    std::string s(static_cast<std::size_t>(st.st_size), '\0');
    std::size_t got = 0;
    while (got < s.size()) {
      const ssize_t n = ::read(fd, s.data() + got, s.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
    if (got == s.size()) text = std::move(s);
  }
  ::close(fd);
  return text;
}

bool SafeDir::remove_file(const std::string& name, std::optional<std::uintmax_t> bytes) const {
  const std::optional<struct stat> st = stat(name);
  if (!st || !S_ISREG(st->st_mode)) return false;
  if (bytes && static_cast<std::uintmax_t>(st->st_size) != *bytes) return false;
  return ::unlinkat(fd_, name.c_str(), 0) == 0;
}

bool SafeDir::remove_dir(const std::string& name) const {
  if (!one_component(name)) {
    errno = EINVAL;
    return false;
  }
  // rmdir(2) removes an empty directory and nothing else: a link fails with ENOTDIR.
  return ::unlinkat(fd_, name.c_str(), AT_REMOVEDIR) == 0;
}

std::vector<std::string> SafeDir::remaining(const std::string& prefix) const {
  std::vector<std::string> out;
  for (const std::string& n : names()) {
    const std::optional<struct stat> st = stat(n);
    if (!st) continue;
    if (S_ISDIR(st->st_mode)) {
      const std::optional<SafeDir> sub = open_sub(n);
      std::vector<std::string> below = sub ? sub->remaining(prefix + n + "/") : std::vector<std::string>{};
      if (below.empty()) below.push_back(prefix + n + "/");
      out.insert(out.end(), below.begin(), below.end());
    } else {
      out.push_back(prefix + n + entry_note(*st));
    }
  }
  return out;
}

bool remove_file_at(const fs::path& file) {
  const std::optional<SafeDir> parent = SafeDir::open(file.parent_path());
  return parent && parent->remove_file(file.filename().string());
}

std::string entry_note(const struct stat& st) {
  if (S_ISLNK(st.st_mode)) return kLinkNote;
  if (S_ISREG(st.st_mode) || S_ISDIR(st.st_mode)) return "";
  return " (not a regular file)";
}

}  // namespace hstdyn::sweep

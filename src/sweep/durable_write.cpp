#include "hstdyn/sweep/durable_write.hpp"

#include <cerrno>
#include <fstream>
#include <sstream>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace hstdyn::sweep {

namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& p, int e) {
  throw std::runtime_error(what + " " + p.string() + ": " + std::strerror(e));
}

}  // namespace

void write_synced(const std::filesystem::path& file, std::string_view content) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) fail("cannot write", file, errno);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : EIO;
      ::close(fd);
      fail("cannot write", file, e);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    fail("cannot sync", file, e);
  }
  if (::close(fd) != 0) fail("cannot close", file, errno);
}

void copy_synced(const std::filesystem::path& from, const std::filesystem::path& to) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (in < 0) fail("cannot read", from, errno);
  const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (out < 0) {
    const int e = errno;
    ::close(in);
    fail("cannot write", to, e);
  }
  const auto give_up = [&](const char* what, const std::filesystem::path& p, int e) {
    ::close(in);
    ::close(out);
    fail(what, p, e);
  };
  std::vector<char> buf(1 << 20);
  for (;;) {
    const ssize_t n = ::read(in, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) give_up("cannot read", from, errno);
    if (n == 0) break;
    for (ssize_t done = 0; done < n;) {
      const ssize_t w = ::write(out, buf.data() + done, static_cast<std::size_t>(n - done));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) give_up("cannot write", to, w < 0 ? errno : EIO);
      done += w;
    }
  }
  if (::fsync(out) != 0) give_up("cannot sync", to, errno);
  ::close(in);
  if (::close(out) != 0) fail("cannot close", to, errno);
}

void sync_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("cannot open", file, errno);
  const int rc = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  if (rc != 0) fail("cannot sync", file, e);
}

std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void sync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail("cannot open", dir, errno);
  // Some filesystems cannot sync a directory (EINVAL): their renames are as durable as they get.
  const int rc = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  if (rc != 0 && e != EINVAL && e != EROFS) fail("cannot sync", dir, e);
}

}  // namespace hstdyn::sweep

#include "hstdyn/sweep/output_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hstdyn/sweep/durable_write.hpp"
#include "hstdyn/core/input_error.hpp"
#include "hstdyn/sweep/safe_remove.hpp"

namespace fs = std::filesystem;

namespace hstdyn::sweep {

std::optional<std::string> file_head(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  std::optional<std::string> head;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    char buf[4096];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n >= 0) head = std::string(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return head;
}

std::optional<std::string> first_line(const fs::path& file) {
  std::optional<std::string> line = file_head(file);
  if (line) line->resize(std::min(line->size(), line->find('\n')));
  return line;
}

OutputFile::OutputFile(OutputPath out, bool force, std::function<bool(const fs::path&)> ours, std::string what)
    : out_(std::move(out)), force_(force), ours_(std::move(ours)), what_(std::move(what)), lock_(out_) {
  refuse_unless_writable(false);
}

void OutputFile::refuse_unless_writable(bool during_run) const {
  std::error_code ec;
  const auto st = fs::symlink_status(out_.target, ec);
  if (!fs::exists(st)) return;
  const std::string when = during_run ? " (it appeared during the run; nothing was written)" : "";
  const std::string at = "'" + out_.target.string() + "' ";
  if (!fs::is_regular_file(st)) throw InputError({}, 0, out_.option, at + "exists and is not a regular file" + when);
  const bool ours = ours_(out_.target);
  if (!ours)
    throw InputError({}, 0, out_.option, at + "exists and is not " + what_ +
                     "; hstdyn never replaces it, with or without --force" + when);
  if (!force_)
    throw InputError({}, 0, out_.option, at + "exists (" + what_ + "); give --force to replace it" + when);
}

OutputFile::~OutputFile() {
  if (!published_ && !staging_.empty()) remove_file_at(staging_);
}

const fs::path& OutputFile::begin() {
  staging_ = out_.beside("partial");
  std::error_code ec;
  const auto st = fs::symlink_status(staging_, ec);
  // Under the lock, a file of this name can only be a killed run's.
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError({}, 0, out_.option, "'" + staging_.string() + "', where hstdyn stages '" +
                     out_.target.string() + "', is not a file hstdyn wrote; move it away");
  remove_file_at(staging_);
  return staging_;
}

void OutputFile::publish_staged() {
  sync_file(staging_);
  refuse_unless_writable(true);
  std::error_code ec;
  const bool replace = fs::exists(fs::symlink_status(out_.target, ec));
  int rc = replace ? std::rename(staging_.c_str(), out_.target.c_str())
                   : ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, out_.target.c_str(), RENAME_NOREPLACE);
  if (rc != 0 && !replace && (errno == EINVAL || errno == ENOSYS)) rc = std::rename(staging_.c_str(), out_.target.c_str());
  if (rc != 0) {
    const int e = errno;
    if (e == EEXIST) refuse_unless_writable(true);
    throw std::runtime_error("cannot publish " + out_.target.string() + ": " + std::strerror(e));
  }
  published_ = true;
  sync_directory(out_.parent);
}

void OutputFile::publish(std::string_view content) {
  write_synced(begin(), content);
  publish_staged();
}

}  // namespace hstdyn::sweep

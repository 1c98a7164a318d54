#include "hstdyn/sweep/output_dir.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>

#include "hstdyn/sweep/durable_write.hpp"
#include "hstdyn/core/input_error.hpp"

namespace fs = std::filesystem;

namespace hstdyn::sweep {

namespace {

Marker planned_marker(const std::string& command, const std::vector<std::string>& names) {
  Marker m{command, {}};
  for (const std::string& n : names) m.entries.push_back({n, std::nullopt});
  return m;
}

}  // namespace

OutputDir::OutputDir(OutputPath out, bool force, std::string command, std::vector<std::string> planned)
    : out_(std::move(out)), force_(force), command_(std::move(command)), planned_(std::move(planned)),
      lock_(out_) {
  refuse_unless_writable(false);
}

OutputDir::State OutputDir::inspect(std::string& why, std::optional<Marker>& marker) const {
  std::error_code ec;
  const auto st = fs::symlink_status(out_.target, ec);
  if (!fs::exists(st)) return State::absent;
  if (!fs::is_directory(st)) {
    why = "exists and is not a directory";
    return State::refused;
  }
  if (fs::is_empty(out_.target, ec) && !ec) return State::empty;
  bool damaged = false;
  marker = read_marker(out_.target, &damaged);
  if (!marker) {
    std::vector<std::string> held;
    for (const auto& e : fs::directory_iterator(out_.target, ec))
      held.push_back(e.path().filename().string() + (e.is_directory() && !e.is_symlink() ? "/" : ""));
    std::sort(held.begin(), held.end());
    why = damaged ? "holds a damaged " + std::string(kMarkerName) + " marker: hstdyn replaces only a "
                    "directory whose marker lists what it wrote, so it leaves this one alone"
                  : "is not empty and is not hstdyn's output (it has no " + std::string(kMarkerName) +
                        " marker; it holds " + first_entries(held) + "); hstdyn never replaces it, with or "
                        "without --force";
    return State::refused;
  }
  const std::vector<std::string> extra = unlisted_entries(out_.target, *marker);
  if (!extra.empty()) {
    why = "holds what hstdyn did not write there: " + first_entries(extra) +
          "; hstdyn replaces its earlier output only when nothing else is in it, so nothing was touched";
    return State::refused;
  }
  return State::ours;
}

void OutputDir::refuse_unless_writable(bool during_run) const {
  std::string why;
  std::optional<Marker> marker;
  const State s = inspect(why, marker);
  const std::string when = during_run ? " (it changed during the run; nothing was written)" : "";
  if (s == State::refused)
    throw InputError({}, 0, out_.option, "'" + out_.target.string() + "' " + why + when);
  if (s == State::ours && !force_)
    throw InputError({}, 0, out_.option, "'" + out_.target.string() + "' exists and is not empty: it holds "
                     "an earlier output of hstdyn; give --force to replace it" + when);
}

const fs::path& OutputDir::begin() {
  const fs::path staging = out_.beside("partial");
  // Under the lock, a staging directory can only be a killed run's: remove what it planned to write.
  if (const std::optional<std::string> why = clear_staging(staging, Marker{}))
    throw InputError({}, 0, out_.option, "'" + staging.string() + "', where hstdyn stages '" +
                     out_.target.string() + "', " + *why + "; move it away");
  std::error_code ec;
  if (!fs::create_directory(staging, ec) || ec)
    throw std::runtime_error("cannot create " + staging.string() + ": " + ec.message());
  // Only now is it this run's, to be removed if the run fails.
  staging_ = staging;
  write_marker(staging_, planned_marker(command_, planned_));
  return staging_;
}

OutputDir::~OutputDir() {
  if (published_ || staging_.empty()) return;
  Marker m = planned_marker(command_, planned_);
  remove_listed(staging_, m);
}

int publish_directory(const fs::path& staging, const OutputPath& out, const std::optional<Marker>& old, bool empty) {
  int rc = 0;
  if (!old && !empty) {
    rc = ::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, out.target.c_str(), RENAME_NOREPLACE);
    if (rc != 0 && (errno == EINVAL || errno == ENOSYS)) rc = std::rename(staging.c_str(), out.target.c_str());
    return rc;
  }
  if (!old) return std::rename(staging.c_str(), out.target.c_str());  // fails if it is no longer empty
  // Atomic: the target is the old output or the new one at every instant. Where the filesystem
  // cannot exchange, the old output is moved aside first.
  rc = ::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, out.target.c_str(), RENAME_EXCHANGE);
  fs::path old_at = staging;
  if (rc != 0 && (errno == EINVAL || errno == ENOSYS)) {
    old_at = out.beside("old");
    rc = std::rename(out.target.c_str(), old_at.c_str());
    if (rc == 0 && (rc = std::rename(staging.c_str(), out.target.c_str())) != 0) {
      const int e = errno;
      std::rename(old_at.c_str(), out.target.c_str());  // the earlier output back in place
      errno = e;
    }
  }
  if (rc == 0 && !remove_listed(old_at, *old).empty()) {
    const fs::path kept = out.beside("kept");
    std::error_code ec;
    fs::rename(old_at, kept, ec);
    std::fprintf(stderr, "hstdyn: warning: files appeared in the earlier output meanwhile; they are kept in %s\n",
                 (ec ? old_at : kept).c_str());
  }
  return rc;
}

void OutputDir::publish() {
  write_marker(staging_, Marker{command_, list_files(staging_)});
  sync_directory(staging_);
  // The target is checked again: something may have appeared there during the run.
  for (int attempt = 0; attempt < 3; ++attempt) {
    std::string why;
    std::optional<Marker> old;
    const State s = inspect(why, old);
    if (s == State::refused || (s == State::ours && !force_)) refuse_unless_writable(true);
    const int rc = publish_directory(staging_, out_, s == State::ours ? old : std::nullopt, s == State::empty);
    if (rc == 0) {
      published_ = true;
      sync_directory(out_.parent);
      return;
    }
    if (errno != EEXIST && errno != ENOTEMPTY)
      throw std::runtime_error("cannot publish " + out_.target.string() + ": " + std::strerror(errno));
  }
  refuse_unless_writable(true);
  throw InputError({}, 0, out_.option, "'" + out_.target.string() + "' keeps changing during the run; nothing was written");
}

}  // namespace hstdyn::sweep

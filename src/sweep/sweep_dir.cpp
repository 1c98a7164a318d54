#include "hstdyn/sweep/sweep_dir.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>

#include "hstdyn/sweep/durable_write.hpp"
#include "hstdyn/core/input_error.hpp"
#include "hstdyn/sweep/output_dir.hpp"
#include "hstdyn/sweep/output_marker.hpp"
#include "hstdyn/sweep/safe_remove.hpp"

namespace fs = std::filesystem;

namespace hstdyn::sweep {

namespace {

Marker sweep_marker(const fs::path& dir, const std::string& command) {
  Marker m{command, {}};
  // Files not written yet are listed without a size: they may appear, or a killed write of them.
  for (const char* f : {"manifest.jsonl", "plan.jsonl", "summary.csv", "sweep.yaml"}) {
    std::error_code ec;
    const bool there = fs::is_regular_file(fs::symlink_status(dir / f, ec));
    m.entries.push_back({f, there ? std::optional<std::uintmax_t>(fs::file_size(dir / f)) : std::nullopt, false});
  }
  m.entries.push_back({"runs", std::nullopt, true});
  return m;
}

}  // namespace

namespace {

fs::path partial_in(const fs::path& dir, const std::string& name) { return dir / ("." + name + ".hstdyn-partial"); }

}  // namespace

void publish_in(const fs::path& dir, const std::vector<std::pair<std::string, std::string_view>>& files) {
  // All written before any is renamed in: a full disk leaves none of them, and no half-written file.
  try {
    for (const auto& [name, content] : files) write_synced(partial_in(dir, name), content);
  } catch (...) {
    for (const auto& f : files) remove_file_at(partial_in(dir, f.first));
    throw;
  }
  for (const auto& f : files) fs::rename(partial_in(dir, f.first), dir / f.first);
}

SweepDir::SweepDir(OutputPath out, std::string command, const std::string& sweep_text,
                   const std::string& plan_text, bool resume, bool force, Staging staging)
    : out_(std::move(out)), command_(std::move(command)), staging_(staging), lock_(out_), at_(out_.target) {
  const std::string at = "'" + out_.target.string() + "' ";
  const auto refuse = [&](const std::string& what) { return InputError({}, 0, out_.option, at + what); };
  std::error_code ec;
  const auto st = fs::symlink_status(out_.target, ec);
  if (!fs::exists(st) || (fs::is_directory(st) && fs::is_empty(out_.target, ec))) {
    // Nothing to resume is a sweep not yet started (perhaps killed before it was published): start it.
    create(sweep_text, plan_text);
    return;
  }
  bool damaged = false;
  const std::optional<Marker> marker = read_marker(out_.target, &damaged);
  if (!marker)
    throw refuse(damaged ? "has a damaged " + std::string(kMarkerName) + " marker; hstdyn leaves it alone"
                         : "is not empty and is not hstdyn's output (no " + std::string(kMarkerName) +
                               " marker); hstdyn never replaces it");
  const std::vector<std::string> extra = unlisted_entries(out_.target, *marker);
  if (!extra.empty()) throw refuse("holds what hstdyn did not write there: " + first_entries(extra) + "; nothing was touched");
  if (resume) {
    if (marker->command.rfind("sweep", 0) != 0) throw refuse("is not a sweep's output (its marker says '" + marker->command + "')");
    if (marker->command != command_)
      throw refuse("is the output of '" + marker->command + "', not of '" + command_ + "': resume it with the same --shard");
    if (read_bytes(out_.target / "sweep.yaml") != sweep_text)
      throw refuse("is a sweep of another file (its sweep.yaml differs from this sweep file)");
    if (read_bytes(out_.target / "plan.jsonl") != plan_text)
      throw refuse("is a sweep of another plan (its plan.jsonl differs from this sweep's runs)");
    return;
  }
  if (!force)
    throw refuse(marker->command.rfind("sweep", 0) == 0
                     ? "holds a sweep already: give --resume to complete it, or --force to replace it"
                     : "exists and is not empty: it holds an earlier output of hstdyn; give --force to replace it");
  // Staged whole, the earlier output is replaced only when the new one is complete.
  if (staging_ == Staging::start)
    if (const std::vector<std::string> left = remove_listed(out_.target, *marker); !left.empty())
      throw refuse("could not be emptied of hstdyn's earlier output: it holds " + first_entries(left));
  create(sweep_text, plan_text);
}

void SweepDir::create(const std::string& sweep_text, const std::string& plan_text) {
  // Built beside the target and renamed in, so that the target is either absent (or empty) or a
  // sweep with its plan and marker: a kill at any instant leaves a state --resume accepts.
  const fs::path staging = out_.beside("partial");
  const Marker planned{command_, {{"sweep.yaml", std::nullopt, false}, {"plan.jsonl", std::nullopt, false},
                                  {"runs", std::nullopt, true}}};
  // Under the lock, a staging directory can only be a killed sweep's: remove what it planned to write.
  if (const std::optional<std::string> why = clear_staging(staging, planned))
    throw InputError({}, 0, out_.option, "'" + staging.string() + "', where hstdyn stages '" +
                     out_.target.string() + "', " + *why + "; move it away");
  std::error_code ec;
  if (!fs::create_directory(staging, ec) || ec)
    throw std::runtime_error("cannot create " + staging.string() + ": " + ec.message());
  try {
    write_marker(staging, planned);
    fs::create_directory(staging / "runs", ec);
    if (ec) throw std::runtime_error("cannot create " + (staging / "runs").string() + ": " + ec.message());
    publish_in(staging, {{"sweep.yaml", sweep_text}, {"plan.jsonl", plan_text}});
    write_marker(staging, sweep_marker(staging, command_));
    sync_directory(staging);
  } catch (...) {
    // A write that failed (a full disk) leaves no staging directory: all it holds is this sweep's.
    remove_listed(staging, planned);
    throw;
  }
  if (staging_ == Staging::whole) {
    at_ = staging;  // published by finish()
    return;
  }
  // rename(2) replaces an empty directory and nothing else; an absent target is taken without
  // replacing whatever may appear there meanwhile.
  const bool empty = fs::exists(fs::symlink_status(out_.target, ec));
  if (publish_directory(staging, out_, std::nullopt, empty) != 0) {
    const int e = errno;
    remove_listed(staging, sweep_marker(staging, command_));
    if (e == EEXIST || e == ENOTEMPTY)
      throw InputError({}, 0, out_.option, "'" + out_.target.string() + "' appeared or changed while the sweep "
                       "was being prepared; nothing was written");
    throw std::runtime_error("cannot create " + out_.target.string() + ": " + std::strerror(e));
  }
  sync_directory(out_.parent);
}

void SweepDir::finish(const std::string& manifest, const std::string& summary_csv) {
  publish_in(at_, {{"manifest.jsonl", manifest}, {"summary.csv", summary_csv}});
  write_marker(at_, sweep_marker(at_, command_));
  sync_directory(at_);
  if (at_ == out_.target) return;
  // Staged whole: the target, under this claim, is still absent, empty or hstdyn's earlier output.
  const std::string at = "'" + out_.target.string() + "' ";
  std::error_code ec;
  const auto st = fs::symlink_status(out_.target, ec);
  const bool there = fs::exists(st), empty = there && fs::is_directory(st) && fs::is_empty(out_.target, ec);
  std::optional<Marker> earlier;
  if (there && !empty) {
    earlier = read_marker(out_.target);
    if (!earlier || !unlisted_entries(out_.target, *earlier).empty())
      throw InputError({}, 0, out_.option, at + "changed while the merge ran; nothing was replaced");
  }
  if (publish_directory(at_, out_, earlier, empty) != 0) {
    if (errno == EEXIST || errno == ENOTEMPTY)
      throw InputError({}, 0, out_.option, at + "appeared or changed while the merge ran; nothing was replaced");
    throw std::runtime_error("cannot publish " + out_.target.string() + ": " + std::strerror(errno));
  }
  at_ = out_.target;
  sync_directory(out_.parent);
}

}  // namespace hstdyn::sweep

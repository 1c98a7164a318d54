#include "sweep_command.hpp"

#include "hstdyn/sweep/output_lock.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "hstdyn/sweep/durable_write.hpp"
#include "hstdyn/core/input_error.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "hstdyn/sweep/output_dir.hpp"
#include "hstdyn/sweep/output_marker.hpp"
#include "hstdyn/sweep/output_path.hpp"
#include "hstdyn/sweep/stop_signals.hpp"
#include "hstdyn/sweep/sweep_dir.hpp"
#include "hstdyn/sweep/sweep_plan.hpp"
#include "hstdyn/sweep/sweep_runner.hpp"
#include "hstdyn/sweep/sweep_schema.hpp"

namespace fs = std::filesystem;

namespace hstdyn::cli {

// The command is written on the sweep layer's output safety and sweeps.
using namespace hstdyn::sweep;

namespace {

// A published run: its directory with a marker (an interrupted one has only a staging directory).
bool published(const fs::path& run_dir) {
  std::error_code ec;
  return fs::is_directory(fs::symlink_status(run_dir, ec)) && read_marker(run_dir).has_value() &&
         fs::is_regular_file(run_dir / "run.json");
}

// The records of the runs, each checked against the plan (a damaged one is refused, naming its file).
std::vector<std::string> records_of(const fs::path& runs, const std::vector<std::pair<std::size_t, std::string>>& runs_in_order) {
  std::vector<std::string> records;
  for (const auto& [index, id] : runs_in_order) {
    if (!published(runs / id))
      throw std::runtime_error("run " + std::to_string(index) + " (" + id + ") has no record in " + runs.string());
    records.push_back(checked_run_record(runs / id, {index, id}));
  }
  return records;
}

std::size_t count_failed(const std::vector<std::string>& records) {
  std::size_t n = 0;
  for (const std::string& r : records) n += r.find("\"status\":\"failed\"") != std::string::npos;
  return n;
}

std::string parameters_text(const Sweep& sweep, const SweepRun& r) {
  std::string s;
  for (std::size_t k = 0; k < sweep.axis_keys.size(); ++k) s += " " + sweep.axis_keys[k] + "=" + r.parameters[k];
  return s;
}

}  // namespace

int cmd_sweep(const SweepOptions& o) {
  // The command line is checked before the sweep file is read.
  const Shard shard = o.shard ? parse_shard(*o.shard) : Shard{};
  OutputPath out;
  if (!o.list) {
    if (o.out.empty())
      throw InputError({}, 0, "--out", "is required to run a sweep (--list prints its runs without running them)");
    out = resolve_output_path(o.out, OutputKind::directory);
  }
  const std::atomic<int>* stop = &stop_signal();
  const Sweep sweep = load_sweep(o.file, stop);
  if (o.list) {
    // Printed once every run is made and checked: a refused sweep prints nothing.
    std::string text;
    for_each_run(sweep, [&](const SweepRun& r) {
      if (shard.has(r.index)) text += std::to_string(r.index) + " " + r.id + parameters_text(sweep, r) + "\n";
    }, stop, o.jobs);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return 0;
  }
  // Every run made and checked, and what is kept of each: its id, its plan line, its track.
  std::vector<std::string> ids;
  ids.reserve(sweep.size);
  SweepTracks tracks;
  std::string plan = plan_settings_line(sweep);
  for_each_run(sweep, [&](const SweepRun& r) {
    ids.push_back(r.id);
    tracks.add(r);
    plan += plan_run_line(sweep, r);
  }, stop, o.jobs);
  throw_if_stopped();  // nothing is written after a stop signal
  SweepDir dir(out, shard.command(), sweep.text, plan, o.resume, o.force);

  // From here a stop keeps the runs finished, for --resume.
  try {
    std::vector<std::size_t> mine, todo;
    for (std::size_t i = 0; i < sweep.size; ++i)
      if (shard.has(i)) mine.push_back(i);
    for (std::size_t i : mine) {
      throw_if_stopped();
      const fs::path run = dir.runs() / ids[i];
      if (!published(run)) {
        todo.push_back(i);
        continue;
      }
      // A run killed between its publication and the release of its claim left its lock file: claimed
      // and released here (refused, and left, if another hstdyn holds it).
      const OutputPath rp = run_path(dir.runs(), ids[i]);
      std::error_code ec;
      if (fs::exists(fs::symlink_status(rp.beside("lock"), ec))) OutputLock stale(rp);
      checked_run_record(run, {i, run.filename().string()});  // a damaged record is refused before any run starts
    }
    const auto t0 = std::chrono::steady_clock::now();
    run_sweep(sweep, todo, ids, tracks, dir.runs(), o.jobs);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::vector<std::pair<std::size_t, std::string>> order;
    for (std::size_t i : mine) order.emplace_back(i, ids[i]);
    const std::vector<std::string> records = records_of(dir.runs(), order);
    throw_if_stopped();
    dir.finish(manifest_text(records), summary_csv(plan_settings(plan, out.target / "plan.jsonl"), records));
    const std::size_t failed = count_failed(records);
    std::printf("hstdyn: sweep of %zu runs%s into %s: %zu ran now, %zu already done, %zu failed; wall %.1f s with %d jobs\n",
                mine.size(), shard.given ? (" (shard " + shard.command().substr(14) + ")").c_str() : "",
                out.target.c_str(), todo.size(), mine.size() - todo.size(), failed, wall, o.jobs);
    return failed > 0 ? 3 : 0;
  } catch (const RunStopped& e) {
    const char* name = sigabbrev_np(e.code());
    std::fprintf(stderr, "hstdyn: stopped by SIG%s; the runs finished are kept in %s: --resume completes the sweep\n",
                 name ? name : "?", out.target.c_str());
    return 128 + e.code();
  }
}

int cmd_sweep_merge(const std::vector<std::string>& inputs, const std::string& out_arg, bool force) {
  struct Input {
    fs::path dir;
    Shard shard;
  };
  std::vector<Input> shards;
  std::string sweep_text, plan_text;
  for (const std::string& raw : inputs) {
    std::error_code ec;
    const fs::path d = fs::weakly_canonical(fs::absolute(raw), ec);
    if (ec || !fs::is_directory(d)) throw InputError(raw, 0, "", "is not a directory");
    bool damaged = false;
    const std::optional<Marker> m = read_marker(d, &damaged);
    if (!m) throw InputError(d, 0, "", damaged ? "has a damaged marker" : "is not hstdyn's output (no marker)");
    const Shard s = shard_of_command(m->command, d);
    if (!fs::is_regular_file(d / "manifest.jsonl"))
      throw InputError(d, 0, "", "is a shard that has not finished (no manifest.jsonl): finish its sweep before merging");
    const std::string t = read_bytes(d / "sweep.yaml"), p = read_bytes(d / "plan.jsonl");
    if (shards.empty()) {
      sweep_text = t;
      plan_text = p;
    } else if (t != sweep_text || p != plan_text) {
      throw InputError(d, 0, "", "is a shard of another sweep than " + shards.front().dir.string() +
                                      " (its sweep.yaml or plan.jsonl differs)");
    }
    if (!shards.empty() && s.count != shards.front().shard.count)
      throw InputError(d, 0, "", "is shard " + s.command().substr(14) + ", of " + std::to_string(s.count) +
                                      " shards, not " + std::to_string(shards.front().shard.count));
    for (const Input& other : shards)
      if (other.shard.index == s.index) throw InputError(d, 0, "", "is the same shard as " + other.dir.string());
    shards.push_back({d, s});
  }
  if (shards.empty()) throw InputError({}, 0, "merge", "expected the shard directories to merge");
  const std::size_t count = shards.front().shard.count;
  if (shards.size() != count)
    throw InputError({}, 0, "merge", "got " + std::to_string(shards.size()) + " shard directories of " +
                                         std::to_string(count) + ": every shard is needed");
  // The shards in any order: run i is in shard i mod N.
  std::vector<const Input*> by_index(count);
  for (const Input& s : shards) by_index[s.shard.index] = &s;
  const Plan plan = checked_plan(plan_text, shards.front().dir / "plan.jsonl");

  // Every run is found and checked before anything is written: its directory published in its
  // shard, the files its marker lists, its record the plan's.
  struct Source {
    fs::path dir;
    std::string command;
    std::vector<std::string> names;
  };
  std::vector<Source> sources;
  std::vector<std::string> records;
  for (const PlannedRun& run : plan.runs) {
    throw_if_stopped();
    const fs::path from = by_index[run.index % count]->dir / "runs" / run.id;
    const std::optional<Marker> m = read_marker(from);
    if (!published(from) || !m)
      throw InputError(from, 0, "", "is missing or incomplete: run " + std::to_string(run.index) + " of the plan");
    Source src{from, m->command, {}};
    for (const MarkerEntry& e : m->entries) {
      std::error_code ec;
      if (e.outputs || !fs::is_regular_file(fs::symlink_status(from / e.path, ec)))
        throw InputError(from, 0, "", "'" + e.path + "', which its marker lists, is missing or not a file: run " +
                                          std::to_string(run.index) + " is incomplete");
      src.names.push_back(e.path);
    }
    records.push_back(checked_run_record(from, run));
    sources.push_back(std::move(src));
  }

  const OutputPath out = resolve_output_path(out_arg, OutputKind::directory);
  for (const Input& s : shards)
    if (s.dir == out.target) throw InputError({}, 0, "--out", "'" + out_arg + "' is one of the shards being merged");
  if (!force) {
    const std::optional<Marker> earlier = read_marker(out.target);
    if (earlier && earlier->command.rfind("sweep", 0) == 0)
      throw InputError({}, 0, "--out", "'" + out.target.string() + "' holds a sweep already: give --force to replace it");
  }
  SweepDir dir(out, "sweep", sweep_text, plan_text, false, force, SweepDir::Staging::whole);
  try {
    for (std::size_t k = 0; k < plan.runs.size(); ++k) {
      throw_if_stopped();
      const Source& src = sources[k];
      OutputDir run(OutputPath{"--out", dir.runs() / plan.runs[k].id, dir.runs(), plan.runs[k].id}, false, src.command,
                    src.names);
      const fs::path staging = run.begin();
      for (const std::string& n : src.names) {
        std::error_code ec;
        fs::create_hard_link(src.dir / n, staging / n, ec);  // the same bytes, without copying them
        if (ec) copy_synced(src.dir / n, staging / n);  // across filesystems
      }
      run.publish();
    }
    throw_if_stopped();
    dir.finish(manifest_text(records), summary_csv(plan.settings, records));
  } catch (...) {
    // Nothing half-built is left: what this merge made is removed, under its claim; an earlier output
    // it was to replace is as it was.
    if (const std::optional<Marker> made = read_marker(dir.path())) remove_listed(dir.path(), *made);
    throw;
  }
  std::printf("hstdyn: merged %zu shards, %zu runs, into %s\n", shards.size(), plan.runs.size(), out.target.c_str());
  return count_failed(records) > 0 ? 3 : 0;
}

}  // namespace hstdyn::cli

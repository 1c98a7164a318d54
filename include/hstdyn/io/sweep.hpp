#pragma once
/// @file
/// A sweep: many runs of one base scenario, varied along axes of dotted scenario keys (any key
/// `--set` takes). `docs/sweeps.md` describes the file; in short:
///
///     scenario: ../scenarios/default.yaml     # the base, relative to the sweep file
///     seed: 1                                 # every run's track.seed, and the random draws
///     track_seeds: shared                     # or per-run: splitmix64(seed + index + 1)
///     set: {duration_s: 4}                    # applied to every run
///     summary: {channels: [axlebox1_az], envelope_band_hz: [400, 2000], segment_s: 1, search_percent: 2}
///     parts:                                  # run lists, concatenated; or one part at the top
///       - grid: {speed_kmh: [100, 200], fault.width_mm: [1, 5]}     # Cartesian product
///         zip: [{fault.type: [outer, inner], fault.position_deg: [0, 10]}]   # varied together
///         random: {count: 8, method: latin-hypercube, axes: {fault.width_mm: {uniform: [1, 5]}}}
///         set: {bearing.model: paper}
///
/// Within a part the runs are the Cartesian product of its factors, the first slowest: each grid
/// axis in the file's order, then each zip group, then the random draws.
///
/// A sweep holds its definition, not its runs: run i is made from it when asked (Sweep::run), so
/// that planning a sweep costs memory for what is kept of each run, not a scenario per run.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hstdyn/core/scenario.hpp"

namespace hstdyn {

/// What summary.csv gives for each of its channels (docs/sweeps.md).
struct SweepSummarySettings {
  std::vector<std::string> channels = {"axlebox1_az"};
  double band_lo = 400, band_hi = 2000;  ///< Hz, demodulation band of the envelope spectrum
  double segment = 1.0;                  ///< s, envelope spectra averaged over segments overlapping by half
  double search = 0.02;                  ///< each line's amplitude: the largest within ± this fraction
};

enum class SweepSeeds { shared, per_run };

struct SweepRun {
  std::size_t index = 0;  ///< position in the run list, from 0
  std::string id;         ///< run_id(scenario)
  /// The value of each of the sweep's axis keys (Sweep::axis_keys) in this run, as compact JSON
  /// taken from the resolved scenario, so typed and in the key's unit.
  std::vector<std::string> parameters;
  /// What a data set labels the run with, compact JSON: fault_type, fault_width_mm, fault_bearing
  /// (0 when healthy), fault_angle_deg (the outer race defect's position, the inner race defect's
  /// angle at t = 0; null for a roller, or healthy), speed_kmh, axle_load_kg (the car's mass over its
  /// four axles), and lines_hz: the bearing's characteristic frequencies at the run's speed.
  std::string labels;
  Scenario scenario;
};

struct SweepParts;  // how the runs are made from the sweep file (src/io/sweep_io.cpp)

struct Sweep {
  std::filesystem::path file;   ///< the sweep file, absolute
  std::string text;             ///< its bytes
  std::filesystem::path base;   ///< the base scenario file, absolute
  std::uint64_t seed = 1;
  SweepSeeds seeds = SweepSeeds::shared;
  SweepSummarySettings summary;
  std::vector<std::string> axis_keys;  ///< every key an axis varies (and track.seed when per-run), in order
  std::size_t size = 0;                ///< the number of runs
  std::shared_ptr<const SweepParts> parts;

  /// Run `index` (from 0 to size - 1): its scenario resolved and checked, and a summary band below its
  /// Nyquist frequency; throws InputError naming the sweep file (or the base scenario), line and key
  /// of a bad value. Safe to call from several threads.
  SweepRun run(std::size_t index) const;
};

/// The most runs a sweep may have: every run is made and checked before the first starts, and this
/// bounds the time that takes (docs/sweeps.md gives the figures).
inline constexpr std::size_t kMaxSweepRuns = 30'000;

/// Reads a sweep file and checks its settings and axes; counts its runs from the sizes of its parts
/// and refuses more than kMaxSweepRuns before anything is drawn or resolved; draws the random axes.
/// Resolves no run. Throws InputError naming the sweep file (or the base scenario), line and key;
/// RunStopped once `stop` is set.
Sweep load_sweep(const std::filesystem::path& file, const std::atomic<int>* stop = nullptr);

/// Makes every run (Sweep::run, on `threads` threads) and passes each to `visit` in index order,
/// having checked that no earlier run has its id (two runs that resolve to the same scenario are an
/// InputError). The first refusal in index order is thrown; RunStopped as soon as `stop` is set.
void for_each_run(const Sweep& sweep, const std::function<void(const SweepRun&)>& visit,
                  const std::atomic<int>* stop = nullptr, int threads = 1);

/// The resolved scenario as canonical JSON: keys sorted, numbers in their shortest round-trip form,
/// the vehicle's values included; output.*, limits.* and file paths left out (a measured track
/// profile is named by the SHA-256 of its bytes instead), so that it means the same on any machine.
std::string canonical_json(const Scenario& scenario);

/// The first 16 hex digits of the SHA-256 of canonical_json(scenario).
std::string run_id(const Scenario& scenario);

/// SHA-256 of bytes, as 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace hstdyn

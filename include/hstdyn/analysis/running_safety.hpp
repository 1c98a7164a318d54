#pragma once
/// @file
/// Running safety of a run's wheels (full3d), from the forces of each rail on its wheel sampled at
/// fs (Hz) at speed V (m/s):
/// - derailment quotient Y/Q of each wheel, Y the lateral force of the wheel on its rail, positive
///   outward (toward the field side: a flange pressing its rail), Q the vertical force; its sliding
///   mean over 2 m of track (every sample; samples with the wheel off its rail, Q ≤ 0, left out of the
///   mean), against Nadal's flange-climbing limit
///       (Y/Q)_Nadal = (tan γ − μ)/(1 + μ tan γ),
///   γ the wheel's steepest flange angle and μ the wheel–rail friction (1.34 for 70° at μ = 0.3);
/// - wheel unloading ΔQ/Q0 = (Q0 − Q)/Q0 of each wheel against its static load Q0 (1 while it is off
///   the rail);
/// - the track shift force ΣY = Y_left − Y_right of each wheelset (the lateral force of the wheelset on
///   the track, positive to the left), its 2 m sliding mean against Prud'homme's limit
///       ΣY_lim = α (10 + P0/3) kN,  P0 the static axle load in kN, α = 1 (passenger vehicles).
/// docs/running-safety.md gives the sources.
///
/// Each measure is also an accumulator fed one sample at a time, in memory bounded by its 2 m window
/// (a run's observer feeds it as the run goes); the functions on whole series feed them, so both give
/// the same bits. Told the record's length, the accumulators also give EN 14363's statistics of the
/// sliding means: taken every 0.5 m of track, their 99.85 % percentile for Y/Q, and the larger in
/// magnitude of the 0.15 % and 99.85 % ones for ΣY (tail_percentile.hpp: exact, in memory of 0.15 %
/// of the means).

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "hstdyn/analysis/tail_percentile.hpp"

namespace hstdyn::analysis {

/// (tan γ − μ)/(1 + μ tan γ).
double nadal_limit(double flange_angle, double friction);

/// α (10 + P0/3) kN, in N, for a static axle load P0 in N.
double prudhomme_limit(double axle_load, double alpha = 1.0);

/// The largest sliding mean of `x` over `window` samples (every start), with the samples where
/// `valid` is false left out of each window's mean (a window of none left out); and the start of
/// its window (sample index). `valid` empty: every sample counts.
struct SlidingMax {
  double value = 0;
  std::size_t at = 0;
  bool found = false;
};
SlidingMax sliding_mean_max(std::span<const double> x, std::size_t window, const std::vector<bool>& valid = {});

/// sliding_mean_max one sample at a time: the window's samples in a ring, the same sums in the same
/// order (the window's first sample taken out, then the next one put in).
class SlidingMeanMax {
 public:
  explicit SlidingMeanMax(std::size_t window);
  /// Also feed the mean of every window whose start is a multiple of `every` samples (and that
  /// holds a valid sample) to each of `tails`.
  void sample_means(std::size_t every, std::vector<TailPercentile> tails);
  void add(double x, bool valid = true) {
    if (window_ == 0) return;
    const std::size_t i = seen_++, slot = slot_;
    if (++slot_ == window_) slot_ = 0;  // i % window, kept as a count
    if (i >= window_ && valid_[slot]) sum_ -= x_[slot], --n_;  // the sample leaving the window
    if (valid) sum_ += x, ++n_;
    x_[slot] = x;
    valid_[slot] = valid;
    if (i + 1 >= window_) evaluate(i + 1 - window_);
  }
  /// The maximum over the windows completed so far.
  const SlidingMax& result() const { return r_; }
  /// The minimum likewise (its first window, as the maximum's): −(the maximum of −x's means), to
  /// the bit, the sums of −x being the negated sums of x.
  const SlidingMax& lowest() const { return low_; }
  const std::vector<TailPercentile>& tails() const { return tails_; }

 private:
  void evaluate(std::size_t start) {
    // The windows start one sample apart: a count of them since the last sampled one, not start % every.
    const bool sampled = every_ > 0 && phase_ == 0;
    if (every_ > 0 && ++phase_ == every_) phase_ = 0;
    if (n_ == 0) return;
    const double mean = sum_ / static_cast<double>(n_);
    if (!r_.found || mean > r_.value) r_.value = mean, r_.at = start, r_.found = true;
    if (!low_.found || mean < low_.value) low_.value = mean, low_.at = start, low_.found = true;
    if (sampled) feed_tails(mean);
  }
  void feed_tails(double mean);
  std::size_t window_, every_ = 0;
  std::vector<TailPercentile> tails_;
  std::vector<double> x_;
  std::vector<char> valid_;
  std::size_t seen_ = 0, n_ = 0;
  std::size_t slot_ = 0, phase_ = 0;  // seen_ % window_; windows evaluated since the last sampled one, % every_
  double sum_ = 0;
  SlidingMax r_, low_;
};

/// The windows of `window` samples, started every `every`, in a record of n samples.
std::size_t sampled_windows(std::size_t n, std::size_t window, std::size_t every);

struct WheelSafety {
  double max_yq_2m = 0;       ///< largest 2 m sliding mean of Y/Q
  double yq_2m_p9985 = 0;     ///< its 99.85 % percentile, the means taken every 0.5 m (NaN: not asked)
  double yq_at = 0;           ///< start of its window, s from the record's start
  double max_unloading = 0;   ///< largest ΔQ/Q0
  double unloading_at = 0;    ///< s
};
struct WheelsetSafety {
  double max_track_shift_2m = 0;  ///< largest 2 m sliding mean of |ΣY|, N
  /// The larger magnitude of the 0.15 % and 99.85 % percentiles of the signed 2 m means every 0.5 m,
  /// N (NaN: not asked).
  double track_shift_2m_percentile = 0;
  double at = 0;                  ///< s
};

/// Per wheel: Y (N, outward positive) and Q (N) series and its static load Q0 (N).
WheelSafety wheel_safety(std::span<const double> Y, std::span<const double> Q, double Q0, double fs, double speed);
/// One wheelset: the left and right wheels' Y series (outward positive).
WheelsetSafety wheelset_safety(std::span<const double> Y_left, std::span<const double> Y_right, double fs,
                               double speed);

/// wheel_safety one sample at a time.
class WheelSafetyAccumulator {
 public:
  /// samples: the record's length, for the percentiles (0: none).
  WheelSafetyAccumulator(double Q0, double fs, double speed, std::size_t samples = 0);
  void add(double Y, double Q) {
    const bool on = Q > 0;
    yq_.add(on ? Y / Q : 0.0, on);
    const double unloading = (q0_ - std::max(Q, 0.0)) / q0_;
    if (unloading > w_.max_unloading) w_.max_unloading = unloading, w_.unloading_at = static_cast<double>(i_) / fs_;
    ++i_;
  }
  WheelSafety result() const;

 private:
  double q0_, fs_;
  SlidingMeanMax yq_;
  WheelSafety w_;
  std::size_t i_ = 0;
};

/// wheelset_safety one sample at a time.
class WheelsetSafetyAccumulator {
 public:
  WheelsetSafetyAccumulator(double fs, double speed, std::size_t samples = 0);
  void add(double Y_left, double Y_right);
  WheelsetSafety result() const;

 private:
  double fs_;
  SlidingMeanMax plus_;  // ΣY to the left; its lowest mean the largest to the right
};

}  // namespace hstdyn::analysis

#pragma once
/// @file
/// The filtered quantities of a run's running safety beside the 2 m sliding means
/// (running_safety.hpp), each fed one sample at a time at fs (Hz), in memory bounded by its
/// percentile's tail or by the values it keeps every 0.5 m (docs/running-safety.md gives the
/// standards and what of them could be checked):
/// - a wheel's vertical force Q low-passed at 20 Hz: its 99.85 % percentile over every sample and its
///   maximum (EN 14363's Q_max); and the quasi-static forces Y_qst, Q_qst: the medians of the
///   20 Hz low-passed Y and Q over the samples on a curve's arc, taken every 0.5 m of track;
/// - a wheelset's wheel unloading rate ΔQ/Q̄ = |Q_l − Q_r| / (Q_l + Q_r) (Q̄ the mean of its two
///   wheels' forces, ΔQ the unloaded wheel's shortfall from it) of the 20 Hz low-passed forces, a
///   wheel's force taken as 0 where it is negative (1 with both off): its maximum and 99.85 %
///   percentile (GB/T 5599, as the literature quotes it);
/// - a car body acceleration band-passed to 0.4 … 10 Hz: its 0.15 % and 99.85 % percentiles over
///   every sample and its r.m.s. over the record (EN 14363's ÿ*, z̈*).
/// The filters are Butterworth's of order 4 (butterworth.hpp), causal, started in the steady state of
/// each signal's mean over its first period of the filter's lowest edge (1/20 Hz = 50 ms for the
/// forces, 1/0.4 Hz = 2.5 s for the accelerations, or the whole record if shorter; those samples held
/// back until then), not of one instant's value; the percentiles tail_percentile.hpp's (linear
/// interpolation between order statistics), the median its p = ½. Each result() first filters what is
/// held back.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "hstdyn/analysis/butterworth.hpp"
#include "hstdyn/analysis/tail_percentile.hpp"

namespace hstdyn::analysis {

inline constexpr int kSafetyFilterOrder = 4;
inline constexpr double kForceLowPassHz = 20;                    ///< Q, Y_qst, Q_qst, ΔQ/Q̄
inline constexpr double kBodyBandLowHz = 0.4, kBodyBandHighHz = 10;  ///< ÿ*, z̈*
inline constexpr double kQuasiStaticSpacing = 0.5;              ///< m, between the values the medians take
/// GB/T 5599-2019's limit of ΔQ/Q̄ as the literature quotes it (not checked against the standard).
inline constexpr double kUnloadingRateLimit = 0.8;

/// k channels through the same filter, started in the steady state of each channel's mean over its
/// first `prime` samples (held back until then, or until flush()), then fed in order: out(y) is called
/// with each filtered sample's k values.
class PrimedFilters {
 public:
  PrimedFilters(const Butterworth& filter, std::size_t channels, std::size_t prime)
      : f_(filter, channels), prime_(std::max<std::size_t>(prime, 1)), y_(channels) {}
  template <class Out>
  void add(const double* x, Out&& out) {
    if (!started_) {
      head_.insert(head_.end(), x, x + f_.channels());
      if (head_.size() >= prime_ * f_.channels()) release(out);
      return;
    }
    f_.filter(x, y_.data());
    out(y_.data());
  }
  template <class Out>
  void flush(Out&& out) {
    if (!started_ && !head_.empty()) release(out);
  }

 private:
  template <class Out>
  void release(Out& out) {
    const std::size_t k = f_.channels(), n = head_.size() / k;
    for (std::size_t c = 0; c < k; ++c) {
      double sum = 0;
      for (std::size_t j = 0; j < n; ++j) sum += head_[j * k + c];
      f_.start(c, sum / static_cast<double>(n));
    }
    started_ = true;
    for (std::size_t j = 0; j < n; ++j) add(head_.data() + j * k, out);
    head_ = {};
  }
  ButterworthBank f_;
  std::size_t prime_;
  std::vector<double> head_;  // the held-back samples, channel after channel
  std::vector<double> y_;
  bool started_ = false;
};

/// The p = ½ percentile of v (linear between the order statistics at ½ (n − 1)); NaN for none.
double median(std::vector<double> v);

/// ΔQ/Q̄ of one sample's forces (N), each taken as 0 where negative.
inline double unloading_rate(double Q_left, double Q_right) {
  const double l = std::max(Q_left, 0.0), r = std::max(Q_right, 0.0);
  return l + r > 0 ? std::abs(l - r) / (l + r) : 1.0;
}

struct WheelForces {
  double q_p9985 = std::numeric_limits<double>::quiet_NaN();  ///< N (NaN: no sample)
  double q_max = std::numeric_limits<double>::quiet_NaN();    ///< N
  double y_qst = std::numeric_limits<double>::quiet_NaN();    ///< N (NaN: no sample on an arc)
  double q_qst = std::numeric_limits<double>::quiet_NaN();    ///< N
  std::size_t arc_values = 0;                                 ///< the values the medians took
};

/// The statistics of one wheel's low-passed forces, fed the filtered values in order.
class WheelForceStatistics {
 public:
  /// samples: the record's length (the percentile's tail); speed in m/s for the 0.5 m spacing.
  WheelForceStatistics(double fs, double speed, std::size_t samples);
  /// Low-passed Y and Q (N) of one sample, and whether the wheel was on a curve's arc then.
  void take(double y, double q, bool on_arc) {
    q_.add(q);
    q_max_ = std::max(q_max_, q);
    if (on_arc && phase_ == 0) y_arc_.push_back(y), q_arc_.push_back(q);
    if (++phase_ == every_) phase_ = 0;  // i_ % every_, kept as a count
    ++i_;
  }
  WheelForces result() const;

 private:
  TailPercentile q_;
  double q_max_ = -std::numeric_limits<double>::infinity();
  std::size_t every_, i_ = 0, phase_ = 0;
  std::vector<double> y_arc_, q_arc_;
};

/// One wheel's Y and Q low-passed and their statistics.
class WheelForceAccumulator {
 public:
  /// samples: the record's length (the percentile's tail); speed in m/s for the 0.5 m spacing.
  WheelForceAccumulator(double fs, double speed, std::size_t samples);
  /// Y and Q (N) of one sample, and whether the wheel is on a curve's arc then.
  void add(double Y, double Q, bool on_arc);
  WheelForces result();

 private:
  PrimedFilters filters_;  // Y, Q
  std::size_t prime_, added_ = 0, taken_ = 0;
  std::vector<char> arc_;  // whether each held-back sample is on the arc
  bool on_arc_ = false;    // the sample being added
  WheelForceStatistics stats_;
};

struct UnloadingRate {
  double max = 0;                                         ///< largest ΔQ/Q̄
  double at = 0;                                          ///< its time, s from the record's start
  double p9985 = std::numeric_limits<double>::quiet_NaN();  ///< 99.85 % percentile (NaN: no sample)
};

/// The statistics of a wheelset's unloading rate, fed its wheels' low-passed forces in order.
class UnloadingRateStatistics {
 public:
  UnloadingRateStatistics(double fs, std::size_t samples);
  /// The left and right wheels' low-passed Q (N).
  void take(double q_left, double q_right) {
    const double rate = unloading_rate(q_left, q_right);
    p_.add(rate);
    if (i_ == 0 || rate > r_.max) r_.max = rate, r_.at = static_cast<double>(i_) / fs_;
    ++i_;
  }
  UnloadingRate result() const;

 private:
  double fs_;
  TailPercentile p_;
  UnloadingRate r_;
  std::size_t i_ = 0;
};

/// A wheelset's two wheels' Q low-passed and the statistics of their unloading rate.
class UnloadingRateAccumulator {
 public:
  UnloadingRateAccumulator(double fs, std::size_t samples);
  /// The left and right wheels' Q (N).
  void add(double Q_left, double Q_right);
  UnloadingRate result();

 private:
  PrimedFilters filters_;  // left, right
  UnloadingRateStatistics stats_;
};

/// Every wheel's Y and Q low-passed once, for both the wheel's statistics (WheelForceAccumulator's)
/// and its wheelset's unloading rate (UnloadingRateAccumulator's), which read the same filtered Q:
/// the same bits as one accumulator of each kind per wheel and per wheelset, with the wheelsets'
/// filters spared.
class LowPassedWheelForces {
 public:
  /// pairs: each wheelset's (left, right) wheels, indices into the `wheels` ones.
  LowPassedWheelForces(std::size_t wheels, std::vector<std::pair<std::size_t, std::size_t>> pairs, double fs,
                       double speed, std::size_t samples);
  /// One sample's Y, Q (N) and on-the-arc flag of every wheel, in the wheels' order.
  void add(const double* Y, const double* Q, const char* on_arc);
  /// Filters what is held back; then wheel() and wheelset() give the results.
  void finish();
  WheelForces wheel(std::size_t w) const { return wheels_[w].result(); }
  UnloadingRate wheelset(std::size_t k) const { return sets_[k].result(); }

 private:
  void take(const double* yq);
  std::size_t k_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  PrimedFilters filters_;  // Y, Q of wheel 0, then of wheel 1, …
  std::size_t prime_, added_ = 0, taken_ = 0;
  std::vector<char> arc_;     // the held-back samples' flags, wheel after wheel
  std::vector<char> on_arc_;  // the sample being added: its flags
  std::vector<double> yq_;    // and its forces, as the filters take them
  std::vector<WheelForceStatistics> wheels_;
  std::vector<UnloadingRateStatistics> sets_;
};


struct BandAcceleration {
  double p0015 = std::numeric_limits<double>::quiet_NaN();  ///< m/s²
  double p9985 = std::numeric_limits<double>::quiet_NaN();  ///< m/s²
  double rms = std::numeric_limits<double>::quiet_NaN();    ///< m/s²
};

/// `channels` accelerations through one bank of band passes, each channel's figures its own.
class BandAccelerationAccumulator {
 public:
  BandAccelerationAccumulator(double fs, std::size_t samples, std::size_t channels = 1);
  void add(double a) { add(&a); }
  /// One sample of every channel.
  void add(const double* a);
  /// Channel c's figures (the first call filters what is held back).
  BandAcceleration result(std::size_t c = 0);

 private:
  void take(const double* b);
  PrimedFilters band_;
  std::vector<TailPercentile> lo_, hi_;
  std::vector<double> sum_sq_;
  std::size_t n_ = 0;
};

}  // namespace hstdyn::analysis

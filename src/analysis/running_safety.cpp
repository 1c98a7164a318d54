#include "hstdyn/analysis/running_safety.hpp"

#include <algorithm>
#include <cmath>

namespace hstdyn::analysis {

namespace {

constexpr double kWindow = 2;     // m
constexpr double kSpacing = 0.5;  // m, between the means the percentiles take
constexpr double kUpper = 0.9985, kLower = 0.0015;

std::size_t window_samples(double fs, double speed) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kWindow / speed * fs)));
}
std::size_t spacing_samples(double fs, double speed) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kSpacing / speed * fs)));
}

}  // namespace

double nadal_limit(double flange_angle, double friction) {
  const double t = std::tan(flange_angle);
  return (t - friction) / (1 + friction * t);
}

double prudhomme_limit(double axle_load, double alpha) { return alpha * (10e3 + axle_load / 3); }

SlidingMeanMax::SlidingMeanMax(std::size_t window) : window_(window), x_(window), valid_(window) {}

void SlidingMeanMax::sample_means(std::size_t every, std::vector<TailPercentile> tails) {
  every_ = every;
  tails_ = std::move(tails);
}

void SlidingMeanMax::feed_tails(double mean) {
  for (TailPercentile& t : tails_) t.add(mean);
}

std::size_t sampled_windows(std::size_t n, std::size_t window, std::size_t every) {
  return n < window || every == 0 ? 0 : (n - window) / every + 1;
}


SlidingMax sliding_mean_max(std::span<const double> x, std::size_t window, const std::vector<bool>& valid) {
  SlidingMeanMax m(window);
  for (std::size_t i = 0; i < x.size(); ++i) m.add(x[i], valid.empty() || valid[i]);
  return m.result();
}

WheelSafetyAccumulator::WheelSafetyAccumulator(double Q0, double fs, double speed, std::size_t samples)
    : q0_(Q0), fs_(fs), yq_(window_samples(fs, speed)) {
  const std::size_t every = spacing_samples(fs, speed), means = sampled_windows(samples, window_samples(fs, speed), every);
  if (means > 0) yq_.sample_means(every, {TailPercentile(kUpper, means)});
}

WheelSafety WheelSafetyAccumulator::result() const {
  WheelSafety w = w_;
  const SlidingMax& m = yq_.result();
  w.max_yq_2m = m.value;
  w.yq_at = static_cast<double>(m.at) / fs_;
  w.yq_2m_p9985 = yq_.tails().empty() ? std::nan("") : yq_.tails().front().value();
  return w;
}

WheelSafety wheel_safety(std::span<const double> Y, std::span<const double> Q, double Q0, double fs, double speed) {
  WheelSafetyAccumulator w(Q0, fs, speed, Y.size());
  for (std::size_t i = 0; i < Y.size(); ++i) w.add(Y[i], Q[i]);
  return w.result();
}

WheelsetSafetyAccumulator::WheelsetSafetyAccumulator(double fs, double speed, std::size_t samples)
    : fs_(fs), plus_(window_samples(fs, speed)) {
  const std::size_t every = spacing_samples(fs, speed), means = sampled_windows(samples, window_samples(fs, speed), every);
  if (means > 0) plus_.sample_means(every, {TailPercentile(kUpper, means), TailPercentile(kLower, means)});
}

void WheelsetSafetyAccumulator::add(double Y_left, double Y_right) {
  // ΣY to the left is Y_left (outward = +y) minus Y_right (outward = −y); both signs count.
  const double plus = Y_left - Y_right;
  plus_.add(plus);
}

WheelsetSafety WheelsetSafetyAccumulator::result() const {
  const SlidingMax& a = plus_.result();
  SlidingMax b = plus_.lowest();  // the largest mean of −ΣY
  b.value = -b.value;
  const SlidingMax& m = b.found && (!a.found || b.value > a.value) ? b : a;
  const auto& t = plus_.tails();
  const double p = t.size() == 2 ? std::max(std::abs(t[0].value()), std::abs(t[1].value())) : std::nan("");
  WheelsetSafety r;
  r.max_track_shift_2m = m.value;
  r.at = static_cast<double>(m.at) / fs_;
  r.track_shift_2m_percentile = p;
  return r;
}

WheelsetSafety wheelset_safety(std::span<const double> Y_left, std::span<const double> Y_right, double fs,
                               double speed) {
  WheelsetSafetyAccumulator w(fs, speed, Y_left.size());
  for (std::size_t i = 0; i < Y_left.size(); ++i) w.add(Y_left[i], Y_right[i]);
  return w.result();
}

}  // namespace hstdyn::analysis

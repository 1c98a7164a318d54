#include "hstdyn/analysis/safety_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace hstdyn::analysis {

namespace {

constexpr double kUpper = 0.9985, kLower = 0.0015;

// TailPercentile needs room for one value at least.
std::size_t at_least_one(std::size_t n) { return std::max<std::size_t>(n, 1); }

// A filter's start: one period of its lowest edge, in samples.
std::size_t prime(double fs, double edge) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(fs / edge)));
}

Butterworth low_pass(double fs) { return Butterworth::low_pass(kSafetyFilterOrder, kForceLowPassHz, fs); }

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = 0.5 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
  const double a = v[lo];
  if (lo + 1 >= v.size()) return a;
  const double b = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(lo) + 1, v.end());
  return a + (h - static_cast<double>(lo)) * (b - a);
}

WheelForceStatistics::WheelForceStatistics(double fs, double speed, std::size_t samples)
    : q_(kUpper, at_least_one(samples)),
      every_(std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kQuasiStaticSpacing / speed * fs)))) {}

WheelForces WheelForceStatistics::result() const {
  WheelForces r;
  if (i_ == 0) return r;
  r.q_p9985 = q_.value();
  r.q_max = q_max_;
  r.y_qst = median(y_arc_);
  r.q_qst = median(q_arc_);
  r.arc_values = y_arc_.size();
  return r;
}

WheelForceAccumulator::WheelForceAccumulator(double fs, double speed, std::size_t samples)
    : filters_(low_pass(fs), 2, prime(fs, kForceLowPassHz)), prime_(prime(fs, kForceLowPassHz)),
      stats_(fs, speed, samples) {}

void WheelForceAccumulator::add(double Y, double Q, bool on_arc) {
  if (added_++ < prime_) arc_.push_back(on_arc);
  on_arc_ = on_arc;
  const double yq[2] = {Y, Q};
  filters_.add(yq, [this](const double* v) {
    // The held-back samples' flags, then the sample's own.
    stats_.take(v[0], v[1], taken_ < arc_.size() ? arc_[taken_] != 0 : on_arc_);
    ++taken_;
  });
}

WheelForces WheelForceAccumulator::result() {
  filters_.flush([this](const double* v) {
    stats_.take(v[0], v[1], taken_ < arc_.size() ? arc_[taken_] != 0 : on_arc_);
    ++taken_;
  });
  return stats_.result();
}

UnloadingRateStatistics::UnloadingRateStatistics(double fs, std::size_t samples)
    : fs_(fs), p_(kUpper, at_least_one(samples)) {}

UnloadingRate UnloadingRateStatistics::result() const {
  UnloadingRate r = r_;
  r.p9985 = p_.value();
  return r;
}

UnloadingRateAccumulator::UnloadingRateAccumulator(double fs, std::size_t samples)
    : filters_(low_pass(fs), 2, prime(fs, kForceLowPassHz)), stats_(fs, samples) {}

void UnloadingRateAccumulator::add(double Q_left, double Q_right) {
  const double q[2] = {Q_left, Q_right};
  filters_.add(q, [this](const double* v) { stats_.take(v[0], v[1]); });
}

UnloadingRate UnloadingRateAccumulator::result() {
  filters_.flush([this](const double* v) { stats_.take(v[0], v[1]); });
  return stats_.result();
}

LowPassedWheelForces::LowPassedWheelForces(std::size_t wheels, std::vector<std::pair<std::size_t, std::size_t>> pairs,
                                           double fs, double speed, std::size_t samples)
    : k_(wheels),
      pairs_(std::move(pairs)),
      filters_(low_pass(fs), 2 * wheels, prime(fs, kForceLowPassHz)),
      prime_(prime(fs, kForceLowPassHz)),
      on_arc_(wheels),
      yq_(2 * wheels),
      wheels_(wheels, WheelForceStatistics(fs, speed, samples)),
      sets_(pairs_.size(), UnloadingRateStatistics(fs, samples)) {}

void LowPassedWheelForces::add(const double* Y, const double* Q, const char* on_arc) {
  if (added_++ < prime_) arc_.insert(arc_.end(), on_arc, on_arc + k_);
  for (std::size_t w = 0; w < k_; ++w) yq_[2 * w] = Y[w], yq_[2 * w + 1] = Q[w], on_arc_[w] = on_arc[w];
  filters_.add(yq_.data(), [this](const double* v) { take(v); });
}

void LowPassedWheelForces::finish() {
  filters_.flush([this](const double* v) { take(v); });
}

void LowPassedWheelForces::take(const double* yq) {
  // The held-back samples' flags, then the sample's own.
  const char* arc = taken_ * k_ < arc_.size() ? arc_.data() + taken_ * k_ : on_arc_.data();
  for (std::size_t w = 0; w < k_; ++w) wheels_[w].take(yq[2 * w], yq[2 * w + 1], arc[w] != 0);
  for (std::size_t s = 0; s < pairs_.size(); ++s) sets_[s].take(yq[2 * pairs_[s].first + 1], yq[2 * pairs_[s].second + 1]);
  ++taken_;
}

BandAccelerationAccumulator::BandAccelerationAccumulator(double fs, std::size_t samples, std::size_t channels)
    : band_(Butterworth::band_pass(kSafetyFilterOrder, kBodyBandLowHz, kBodyBandHighHz, fs), channels,
            prime(fs, kBodyBandLowHz)),
      lo_(channels, TailPercentile(kLower, at_least_one(samples))),
      hi_(channels, TailPercentile(kUpper, at_least_one(samples))),
      sum_sq_(channels, 0.0) {}

void BandAccelerationAccumulator::add(const double* a) {
  band_.add(a, [this](const double* v) { take(v); });
}

void BandAccelerationAccumulator::take(const double* b) {
  for (std::size_t c = 0; c < sum_sq_.size(); ++c) {
    lo_[c].add(b[c]);
    hi_[c].add(b[c]);
    sum_sq_[c] += b[c] * b[c];
  }
  ++n_;
}

BandAcceleration BandAccelerationAccumulator::result(std::size_t c) {
  band_.flush([this](const double* v) { take(v); });
  BandAcceleration r;
  if (n_ == 0) return r;
  r.p0015 = lo_[c].value();
  r.p9985 = hi_[c].value();
  r.rms = std::sqrt(sum_sq_[c] / static_cast<double>(n_));
  return r;
}

}  // namespace hstdyn::analysis

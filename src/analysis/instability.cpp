#include "hstdyn/analysis/instability.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include <unsupported/Eigen/FFT>

#include "hstdyn/analysis/spectral.hpp"

namespace hstdyn::analysis {

namespace {

constexpr double kWindow = 100, kStep = 10;     // m
constexpr double kBandHalfWidth = 2;            // Hz
constexpr double kF0Low = 1, kF0High = 20;      // Hz

}  // namespace

std::vector<double> fft_band_pass(std::span<const double> x, double fs, double lo, double hi) {
  const std::size_t n = x.size();
  std::vector<double> in(x.begin(), x.end()), out(n);
  std::vector<std::complex<double>> X;
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  fft.fwd(X, in);
  for (std::size_t k = 0; k < X.size(); ++k) {
    const double f = static_cast<double>(k) * fs / static_cast<double>(n);
    if (f < lo || f > hi) X[k] = 0;
  }
  fft.inv(out, X, n);
  return out;
}

namespace {

void check_arguments(double fs, double speed, double bogie_mass_kg) {
  if (!(fs > 0) || !(speed > 0) || !(bogie_mass_kg > 0) || !std::isfinite(fs))
    throw std::invalid_argument("en14363_instability: fs, speed and mass must be positive");
}

// Lagrange's weights at τ of the nodes k − offset, k = 0 … points − 1.
void lagrange_weights(double tau, std::size_t offset, std::size_t points, double* w) {
  for (std::size_t k = 0; k < points; ++k) {
    double v = 1;
    const double tk = static_cast<double>(k) - static_cast<double>(offset);
    for (std::size_t m = 0; m < points; ++m)
      if (m != k) {
        const double tm = static_cast<double>(m) - static_cast<double>(offset);
        v *= (tau - tm) / (tk - tm);
      }
    w[k] = v;
  }
}

// Steps 1 to 4 on ÿ⁺ of n samples at fs, given as `kept`: every d-th sample (of the record low-passed
// when d > 1). The windows are the record's own, of lround(100 m/V · fs) samples every
// lround(10 m/V · fs); for d > 1 the band-passed values between the kept ones are interpolated
// (degree 7 through the 8 nearest: the band, at most 22 Hz, is a tenth of fs/d or less).
InstabilityCheck criterion(std::span<const double> kept, double fs, std::size_t d, std::size_t n, double speed,
                           double limit) {
  InstabilityCheck c;
  c.limit = limit;
  const auto window = static_cast<std::size_t>(std::lround(kWindow / speed * fs));
  const auto step = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kStep / speed * fs)));
  if (window < 2 || n < window) return c;
  c.evaluated = true;
  const double rate = fs / static_cast<double>(d);
  {  // the spectrum freed before the band-pass
    const Spectrum1D s = amplitude_spectrum(kept, rate);
    double best = -1;
    for (std::size_t k = 0; k < s.frequency.size(); ++k)
      if (s.frequency[k] >= kF0Low && s.frequency[k] <= kF0High && s.value[k] > best)
        best = s.value[k], c.f0 = s.frequency[k];
  }
  const std::vector<double> y = fft_band_pass(kept, rate, std::max(0.0, c.f0 - kBandHalfWidth), c.f0 + kBandHalfWidth);
  const auto judge = [&](double sum, std::size_t i) {
    const double rms = std::sqrt(sum / static_cast<double>(window));
    if (rms > c.max_sliding_rms) c.max_sliding_rms = rms, c.at_time = static_cast<double>(i) / fs;
  };
  if (d == 1) {
    for (std::size_t i = 0; i + window <= y.size(); i += step) {
      double sum = 0;
      for (std::size_t j = i; j < i + window; ++j) sum += y[j] * y[j];
      judge(sum, i);
    }
  } else {
    // Σ y_j² over each step's samples (whole, and its first `rest`), a window being `whole` steps and
    // `rest` samples: one pass over the record's samples, interpolated.
    constexpr std::size_t kPoints = 8;
    const std::size_t points = std::min(kPoints, y.size()), mid = points / 2 - (points >= 2 ? 1 : 0);
    const std::size_t whole = window / step, rest = window % step;
    std::vector<std::array<double, kPoints>> interior(d);  // the weights at j = m d + r, r = 0 … d − 1
    for (std::size_t r = 0; r < d; ++r)
      lagrange_weights(static_cast<double>(r) / static_cast<double>(d), mid, points, interior[r].data());
    std::vector<double> full, head;
    full.reserve(n / step + 1), head.reserve(n / step + 1);
    double sum = 0, w[kPoints];
    // m = j / d, r = j % d and q = j % step kept as counts, not divided out at every sample.
    for (std::size_t j = 0, m = 0, r = 0, q = 0; j < n; ++j) {
      const std::size_t start = std::min(m - std::min(m, mid), y.size() - points);
      const double* weights = interior[r].data();
      if (m - start != mid) {  // at the record's ends
        lagrange_weights(static_cast<double>(r) / static_cast<double>(d), m - start, points, w);
        weights = w;
      }
      const double* at = y.data() + start;
      double v = 0;
      if (points == kPoints) {  // the same sum, its length known to the compiler
        for (std::size_t k = 0; k < kPoints; ++k) v += weights[k] * at[k];
      } else {
        for (std::size_t k = 0; k < points; ++k) v += weights[k] * at[k];
      }
      sum += v * v;
      if (rest > 0 && q == rest - 1) head.push_back(sum);
      if (q == step - 1) full.push_back(sum), sum = 0;
      if (++q == step) q = 0;
      if (++r == d) r = 0, ++m;
    }
    // head[b] is the sum over block b's first `rest` samples, full[b] over the whole block.
    for (std::size_t b = 0, i = 0; i + window <= n; ++b, i += step) {
      double total = 0;
      for (std::size_t k = b; k < b + whole; ++k) total += full[k];
      if (rest > 0) total += head[b + whole];
      judge(total, i);
    }
  }
  c.unstable = c.max_sliding_rms > c.limit;
  return c;
}

constexpr double kResampledRate = 250;  // Hz, fs' at least
constexpr double kAttenuation = 160;    // dB, the FIR's stop band and (as 10^(-A/20)) its pass band ripple

// The modified Bessel function I0 by its series Σ ((x/2)^k / k!)², to the last bit for Kaiser's β.
double bessel_i0(double x) {
  double term = 1, sum = 1;
  for (int k = 1; term > 1e-17 * sum; ++k) {
    const double r = x / (2 * k);
    term *= r * r;
    sum += term;
  }
  return sum;
}

}  // namespace

InstabilityAccumulator InstabilityAccumulator::against(double limit, double fs, double speed, std::size_t samples) {
  // A bogie of 1 kg sizes the resampling, which does not depend on it; the limit is the caller's.
  InstabilityAccumulator a(fs, speed, 1.0, samples);
  if (!(limit > 0)) throw std::invalid_argument("en14363_instability: the limit must be positive");
  a.limit_ = limit;
  return a;
}

InstabilityAccumulator::InstabilityAccumulator(double fs, double speed, double bogie_mass_kg, std::size_t samples)
    : fs_(fs), speed_(speed), limit_((12 - bogie_mass_kg / 1000 / 5) / 2) {
  check_arguments(fs, speed, bogie_mass_kg);
  d_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(fs / kResampledRate)));
  // A step that divides the record's length keeps its period, and so the FFT's lines, exactly.
  for (std::size_t d = d_; samples > 0 && 2 * d >= d_ && d > 1; --d)
    if (samples % d == 0) {
      d_ = d;
      break;
    }
  kept_.reserve(samples > 0 ? (samples - 1) / d_ + 1 : 0);
  if (d_ == 1) return;
  // Kaiser's window design: β and the length for the attenuation over the transition from the pass
  // band's edge to fs' − edge, the cut-off midway (fs'/2).
  const double rate = fs / static_cast<double>(d_), edge = kF0High + kBandHalfWidth;
  const double transition = 2 * std::numbers::pi * (rate - 2 * edge) / fs;  // rad per sample
  const double beta = 0.1102 * (kAttenuation - 8.7);
  h_ = static_cast<std::size_t>(std::ceil((kAttenuation - 8) / (2.285 * transition) / 2));
  const double cutoff = rate / 2 / fs;  // cycles per sample
  taps_.resize(2 * h_ + 1);
  double sum = 0;
  for (std::size_t k = 0; k < taps_.size(); ++k) {
    const double j = static_cast<double>(k) - static_cast<double>(h_);
    const double r = j / static_cast<double>(h_);
    const double sinc = j == 0 ? 2 * cutoff : std::sin(2 * std::numbers::pi * cutoff * j) / (std::numbers::pi * j);
    taps_[k] = sinc * bessel_i0(beta * std::sqrt(1 - r * r)) / bessel_i0(beta);
    sum += taps_[k];
  }
  for (double& g : taps_) g /= sum;  // unit gain at 0 Hz
  ring_.assign(2 * h_ + d_ + 2, 0.0);
}

// The resampled value m: the taps centred on input m D, the record taken as periodic (as the FFT's
// band-pass takes it): beyond its end, its start; before its start, its end.
void InstabilityAccumulator::resample(std::size_t m) {
  const auto n = static_cast<long>(n_), centre = static_cast<long>(m * d_), h = static_cast<long>(h_);
  double v = 0;
  for (long k = -h; k <= h; ++k) {
    const long j = ((centre + k) % n + n) % n;
    v += taps_[static_cast<std::size_t>(k + h)] * input(static_cast<std::size_t>(j));
  }
  kept_[m] = v;
}

// resample(m) for a value whose taps all lie within the inputs still in the ring (no wrap at the
// record's ends): the same products summed in the same order, over the ring's two runs, without an
// index reduced per tap.
void InstabilityAccumulator::resample_inside(std::size_t m) {
  const std::size_t size = ring_.size(), first = m * d_ - h_, taps = taps_.size();
  const std::size_t slot = first % size, run = std::min(taps, size - slot);
  const double* t = taps_.data();
  const double* x = ring_.data() + slot;
  double v = 0;
  for (std::size_t k = 0; k < run; ++k) v += t[k] * x[k];
  x = ring_.data();
  for (std::size_t k = run; k < taps; ++k) v += t[k] * x[k - run];
  kept_[m] = v;
}

// Sample j: the first 2h + 1 of the record are kept apart for the wrap at its end.
double InstabilityAccumulator::input(std::size_t j) const {
  return j < head_.size() ? head_[j] : ring_[j % ring_.size()];
}

void InstabilityAccumulator::add_slow(double a) {
  if (finished_) throw std::logic_error("InstabilityAccumulator::add after finish");
  if (d_ == 1) {
    kept_.push_back(a);
    return;
  }
  if (head_.size() < 2 * h_ + 1) head_.push_back(a);
  ring_[slot_] = a;
  if (++slot_ == ring_.size()) slot_ = 0;  // n_ % the ring's size, kept as a count
  ++n_;
  // Every value whose taps the inputs now reach; those that reach before the start wait for the end.
  while (next_ * d_ + h_ < n_) {
    kept_.push_back(0);
    if (next_ * d_ >= h_) resample_inside(next_);
    ++next_;
  }
}

InstabilityCheck InstabilityAccumulator::finish() {
  if (finished_) throw std::logic_error("InstabilityAccumulator::finish called twice");
  finished_ = true;
  if (d_ > 1 && n_ > 0) {
    while (next_ * d_ < n_) kept_.push_back(0), resample(next_++);
    for (std::size_t m = 0; m < kept_.size() && m * d_ < h_; ++m) resample(m);
  }
  const InstabilityCheck c = criterion(kept_, fs_, d_, d_ == 1 ? kept_.size() : n_, speed_, limit_);
  kept_ = {};
  return c;
}

InstabilityCheck en14363_instability(std::span<const double> a, double fs, double speed, double bogie_mass_kg) {
  InstabilityAccumulator acc(fs, speed, bogie_mass_kg, a.size());
  for (double v : a) acc.add(v);
  return acc.finish();
}

}  // namespace hstdyn::analysis

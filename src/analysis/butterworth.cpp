#include "hstdyn/analysis/butterworth.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hstdyn::analysis {

namespace {

void check(int order, double cutoff, double fs) {
  if (order <= 0 || order % 2 != 0) throw std::invalid_argument("Butterworth: the order must be even and positive");
  if (!(cutoff > 0) || !(fs > 0)) throw std::invalid_argument("Butterworth: cut-off and sample rate must be positive");
}

double ratio(double f, double cutoff, double fs) {
  return std::tan(std::numbers::pi * f / fs) / std::tan(std::numbers::pi * cutoff / fs);
}

}  // namespace

double butterworth_low_pass_gain(int order, double cutoff, double f, double fs) {
  if (cutoff >= fs / 2) return 1;
  return 1 / std::sqrt(1 + std::pow(ratio(f, cutoff, fs), 2 * order));
}

double butterworth_high_pass_gain(int order, double cutoff, double f, double fs) {
  if (f <= 0) return 0;
  return 1 / std::sqrt(1 + std::pow(1 / ratio(f, cutoff, fs), 2 * order));
}

void Butterworth::append(int order, double cutoff, bool high) {
  check(order, cutoff, fs_);
  if (!high && cutoff >= fs_ / 2) return;  // nothing of the record lies above fs/2
  if (high && cutoff >= fs_ / 2) throw std::invalid_argument("Butterworth: a high pass's cut-off must lie below fs/2");
  // The bilinear transform of ω_c² / (s² + (ω_c/Q) s + ω_c²) (or s² over it), ω_c pre-warped:
  // with K = tan(π f_c/fs), s/ω_c = (z − 1)/(K (z + 1)).
  const double K = std::tan(std::numbers::pi * cutoff / fs_);
  for (int k = 0; k < order / 2; ++k) {
    const double inv_q = 2 * std::sin(std::numbers::pi * (2 * k + 1) / (2.0 * order));
    const double norm = 1 / (1 + K * inv_q + K * K);
    Section s;
    if (high) {
      s.b0 = norm, s.b1 = -2 * norm, s.b2 = norm;
    } else {
      s.b0 = K * K * norm, s.b1 = 2 * s.b0, s.b2 = s.b0;
    }
    s.a1 = 2 * (K * K - 1) * norm;
    s.a2 = (1 - K * inv_q + K * K) * norm;
    sections_.push_back(s);
  }
}

Butterworth Butterworth::low_pass(int order, double cutoff, double fs) {
  Butterworth b(fs);
  b.append(order, cutoff, false);
  return b;
}

Butterworth Butterworth::high_pass(int order, double cutoff, double fs) {
  Butterworth b(fs);
  b.append(order, cutoff, true);
  return b;
}

Butterworth Butterworth::band_pass(int order, double lo, double hi, double fs) {
  Butterworth b(fs);
  b.append(order, lo, true);
  b.append(order, hi, false);
  return b;
}

void Butterworth::start(double level) {
  // Each section in the steady state of a constant input u: its output G u, G its gain at 0 Hz.
  double u = level;
  for (Section& s : sections_) {
    const double g = (s.b0 + s.b1 + s.b2) / (1 + s.a1 + s.a2), y = g * u;
    s.s2 = s.b2 * u - s.a2 * y;
    s.s1 = s.b1 * u - s.a1 * y + s.s2;
    u = y;
  }
  started_ = true;
}

ButterworthBank::ButterworthBank(const Butterworth& design, std::size_t channels)
    : k_(channels), sections_(design.sections_), s1_(sections_.size() * channels), s2_(sections_.size() * channels) {}

void ButterworthBank::start(std::size_t c, double level) {
  // Butterworth::start's steps, on channel c's states.
  double u = level;
  for (std::size_t j = 0; j < sections_.size(); ++j) {
    const Butterworth::Section& s = sections_[j];
    const double g = (s.b0 + s.b1 + s.b2) / (1 + s.a1 + s.a2), y = g * u;
    s2_[j * k_ + c] = s.b2 * u - s.a2 * y;
    s1_[j * k_ + c] = s.b1 * u - s.a1 * y + s2_[j * k_ + c];
    u = y;
  }
}

std::complex<double> Butterworth::response(double f) const {
  const std::complex<double> z1 = std::polar(1.0, -2 * std::numbers::pi * f / fs_);  // z⁻¹
  std::complex<double> h = 1;
  for (const Section& s : sections_) h *= (s.b0 + z1 * (s.b1 + z1 * s.b2)) / (1.0 + z1 * (s.a1 + z1 * s.a2));
  return h;
}

}  // namespace hstdyn::analysis

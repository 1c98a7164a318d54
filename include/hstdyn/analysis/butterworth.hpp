#pragma once
/// @file
/// Butterworth filters of even order n as n/2 second-order sections in series, run causally one
/// sample at a time: the analog prototype's sections
///   low pass   ω_c² / (s² + (ω_c/Q_k) s + ω_c²),   high pass   s² / (s² + (ω_c/Q_k) s + ω_c²),
///   1/Q_k = 2 sin(π (2k + 1)/(2n)),  k = 0 … n/2 − 1,
/// mapped by the bilinear transform s = 2 fs (z − 1)/(z + 1) with the cut-off pre-warped,
/// ω_c = 2 fs tan(π f_c/fs), so that the digital filter's gain is the Butterworth's exactly on the
/// warped axis:
///   low pass   |H(f)| = 1/sqrt(1 + (tan(π f/fs)/tan(π f_c/fs))^{2n}),
///   high pass  |H(f)| = 1/sqrt(1 + (tan(π f_c/fs)/tan(π f/fs))^{2n}),
/// 1/√2 at f_c, 1 (low pass) or 0 (high pass) at 0 Hz, 0 (low pass) at fs/2. A band pass is a high
/// pass at its lower edge followed by a low pass at its upper one: its gain the product.
/// A low pass whose cut-off is at fs/2 or above passes the signal as it is (nothing of the record lies
/// above fs/2). The sections start in the steady state of a level held since −∞ (start(); the first
/// sample if not told), so a constant offset starts no transient. Causal: the output lags the input (a low pass's group delay
/// near 0 Hz is Σ_k 1/Q_k /(2π f_c): 2.613/(2π f_c) for n = 4, 21 ms at 20 Hz), which leaves a record's
/// percentiles, medians and r.m.s. unchanged but for its ends.

#include <complex>
#include <cstddef>
#include <vector>

namespace hstdyn::analysis {

/// The closed-form gains above (f, f_c, fs in Hz, 0 ≤ f < fs/2).
double butterworth_low_pass_gain(int order, double cutoff, double f, double fs);
double butterworth_high_pass_gain(int order, double cutoff, double f, double fs);

class Butterworth {
 public:
  /// @throws std::invalid_argument for an odd or non-positive order, a cut-off or fs ≤ 0, or a high
  /// pass's cut-off at fs/2 or above.
  static Butterworth low_pass(int order, double cutoff, double fs);
  static Butterworth high_pass(int order, double cutoff, double fs);
  /// High pass at `lo`, then low pass at `hi`, each of `order`.
  static Butterworth band_pass(int order, double lo, double hi, double fs);

  /// Puts every section in the steady state of `level` held since −∞.
  void start(double level);
  /// The next output for the next input (the first, unless start() was called, sets the level).
  double filter(double x) {
    if (!started_) start(x);
    for (Section& s : sections_) {
      const double y = s.b0 * x + s.s1;
      s.s1 = s.b1 * x - s.a1 * y + s.s2;
      s.s2 = s.b2 * x - s.a2 * y;
      x = y;
    }
    return x;
  }
  /// The frequency response at f (Hz) from the sections' coefficients: Π_k H_k(e^{i 2π f/fs}).
  std::complex<double> response(double f) const;

 private:
  struct Section {
    double b0 = 0, b1 = 0, b2 = 0, a1 = 0, a2 = 0;  // y = (b0 + b1 z⁻¹ + b2 z⁻²)/(1 + a1 z⁻¹ + a2 z⁻²) x
    double s1 = 0, s2 = 0;                          // transposed direct form II state
  };
  void append(int order, double cutoff, bool high);
  Butterworth(double fs) : fs_(fs) {}
  friend class ButterworthBank;
  double fs_;
  std::vector<Section> sections_;
  bool started_ = false;
};

/// k channels through the same filter, each as its own Butterworth would run it (the same operations
/// in the same order: the same bits), their states side by side so that each section is one loop over
/// the channels, which the compiler may vectorise.
class ButterworthBank {
 public:
  ButterworthBank(const Butterworth& design, std::size_t channels);
  std::size_t channels() const { return k_; }
  /// Puts channel c's sections in the steady state of `level` held since −∞ (Butterworth::start).
  void start(std::size_t c, double level);
  /// The next outputs y[0 … k) for the next inputs x[0 … k) (y may be x).
  void filter(const double* x, double* y) {
    if (y != x)
      for (std::size_t ch = 0; ch < k_; ++ch) y[ch] = x[ch];
    // The sections in place on y: y and the states are three arrays apart (restrict), so the loop
    // over the channels needs no overlap check to run on vectors.
    double* __restrict out = y;
    for (std::size_t j = 0; j < sections_.size(); ++j) {
      const Butterworth::Section c = sections_[j];
      double* __restrict s1 = s1_.data() + j * k_;
      double* __restrict s2 = s2_.data() + j * k_;
      for (std::size_t ch = 0; ch < k_; ++ch) {
        const double u = out[ch], v = c.b0 * u + s1[ch];
        s1[ch] = c.b1 * u - c.a1 * v + s2[ch];
        s2[ch] = c.b2 * u - c.a2 * v;
        out[ch] = v;
      }
    }
  }

 private:
  std::size_t k_;
  std::vector<Butterworth::Section> sections_;  // the coefficients (their states unused)
  std::vector<double> s1_, s2_;                 // section j's state of channel c at j k + c
};

}  // namespace hstdyn::analysis

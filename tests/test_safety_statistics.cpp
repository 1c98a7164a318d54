// The filtered running-safety quantities (analysis/butterworth.hpp, analysis/safety_statistics.hpp)
// against closed forms: the Butterworth's gain, and percentiles, medians and unloading rates of signals
// whose answer is known analytically.

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hstdyn/analysis/butterworth.hpp"
#include "hstdyn/analysis/running_safety.hpp"
#include "hstdyn/analysis/safety_statistics.hpp"

namespace hstdyn {
namespace {

using namespace analysis;
constexpr double kPi = std::numbers::pi;

// The amplitude of y's component at f over the last `cycles` whole cycles: the projection on sine and
// cosine.
double amplitude_at(const std::vector<double>& y, double f, double fs, int cycles) {
  const auto n = static_cast<std::size_t>(std::lround(cycles * fs / f));
  double s = 0, c = 0;
  for (std::size_t j = y.size() - n; j < y.size(); ++j) {
    const double t = static_cast<double>(j) / fs;
    s += y[j] * std::sin(2 * kPi * f * t), c += y[j] * std::cos(2 * kPi * f * t);
  }
  return 2 * std::hypot(s, c) / static_cast<double>(n);
}

TEST(Butterworth, GainIsTheClosedForm) {
  const double fs = 1000;
  // 1/√2 at the cut-off, whatever the order; the coefficients' response against the closed form.
  for (const int order : {2, 4, 6}) {
    EXPECT_NEAR(butterworth_low_pass_gain(order, 20, 20, fs), 1 / std::sqrt(2.0), 1e-15);
    const Butterworth lp = Butterworth::low_pass(order, 20, fs), hp = Butterworth::high_pass(order, 0.4, fs);
    EXPECT_NEAR(std::abs(lp.response(20)), 1 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(std::abs(hp.response(0.4)), 1 / std::sqrt(2.0), 1e-9);
    for (const double f : {0.1, 1.0, 5.0, 19.0, 40.0, 100.0, 400.0}) {
      EXPECT_NEAR(std::abs(lp.response(f)), butterworth_low_pass_gain(order, 20, f, fs), 1e-12) << order << " " << f;
      EXPECT_NEAR(std::abs(hp.response(f)), butterworth_high_pass_gain(order, 0.4, f, fs), 1e-9) << order << " " << f;
    }
  }
  // Fourth order, 20 Hz at 1 kHz: at 40 Hz, (tan(0.04π)/tan(0.02π))⁸ = 2.00795⁸ = 264.25 (the warping
  // lifts the analog filter's 2⁸), a gain of 1/sqrt(265.25) = 0.06140 (the analog one's 1/sqrt(257)).
  EXPECT_NEAR(butterworth_low_pass_gain(4, 20, 40, fs), 0.06140, 1e-5);
  // The band pass: the product of its two edges' gains.
  const Butterworth bp = Butterworth::band_pass(4, 0.4, 10, fs);
  for (const double f : {0.2, 0.4, 2.0, 10.0, 30.0})
    EXPECT_NEAR(std::abs(bp.response(f)),
                butterworth_high_pass_gain(4, 0.4, f, fs) * butterworth_low_pass_gain(4, 10, f, fs), 1e-9);
  EXPECT_THROW(Butterworth::low_pass(3, 20, fs), std::invalid_argument);
  EXPECT_THROW(Butterworth::high_pass(4, 600, fs), std::invalid_argument);
}

TEST(Butterworth, FiltersSinesByItsGainAndStartsSteady) {
  const double fs = 1000;
  // A sine's amplitude after the transient (poles decaying as e^{−2π 20 sin(π/8) t}: e^{−48} by 1 s),
  // over its last 10 cycles (whole numbers of samples).
  for (const double f : {5.0, 20.0, 40.0, 100.0}) {
    Butterworth lp = Butterworth::low_pass(4, 20, fs);
    std::vector<double> y;
    for (int j = 0; j < 3000; ++j) y.push_back(lp.filter(std::sin(2 * kPi * f * j / fs)));
    EXPECT_NEAR(amplitude_at(y, f, fs, 10), butterworth_low_pass_gain(4, 20, f, fs), 1e-9) << f;
  }
  // A constant: the low pass passes it from the first sample, the high pass gives 0.
  Butterworth lp = Butterworth::low_pass(4, 20, fs), hp = Butterworth::high_pass(4, 0.4, fs);
  for (int j = 0; j < 100; ++j) {
    EXPECT_NEAR(lp.filter(7.5), 7.5, 1e-12);
    EXPECT_NEAR(hp.filter(7.5), 0.0, 1e-12);
  }
  // A cut-off at fs/2 or above: nothing to remove.
  Butterworth all = Butterworth::low_pass(4, 600, fs);
  EXPECT_EQ(all.filter(3.25), 3.25);
  EXPECT_EQ(all.filter(-1.5), -1.5);
}

TEST(Butterworth, BankRunsEachChannelAsItsOwnFilter) {
  // Channels of different signals and start levels through one bank: every output the bits its own
  // Butterworth gives, for the low pass, the band pass and a low pass that passes all (no sections),
  // with the outputs written over the inputs too.
  const double fs = 2000;
  const std::size_t k = 5;
  for (const Butterworth& design : {Butterworth::low_pass(4, 20, fs), Butterworth::band_pass(4, 0.4, 10, fs),
                                    Butterworth::low_pass(4, 1500, fs)}) {
    ButterworthBank bank(design, k);
    std::vector<Butterworth> own(k, design);
    for (std::size_t c = 0; c < k; ++c) {
      const double level = 1e3 * static_cast<double>(c) - 1.5e3;
      bank.start(c, level);
      own[c].start(level);
    }
    double x[k], y[k];
    for (int j = 0; j < 3000; ++j) {
      for (std::size_t c = 0; c < k; ++c)
        x[c] = 1e3 * std::sin(2 * kPi * (3.0 + 7.0 * static_cast<double>(c)) * j / fs) + 100.0 * static_cast<double>(c);
      if (j % 2 == 0) {
        bank.filter(x, y);
      } else {
        bank.filter(x, x);
        for (std::size_t c = 0; c < k; ++c) y[c] = x[c];
      }
      for (std::size_t c = 0; c < k; ++c) {
        const double expected = own[c].filter(1e3 * std::sin(2 * kPi * (3.0 + 7.0 * static_cast<double>(c)) * j / fs) +
                                              100.0 * static_cast<double>(c));
        ASSERT_EQ(y[c], expected) << j << " " << c;
      }
    }
  }
}

TEST(Butterworth, LowPassDelaysARampByItsGroupDelay) {
  // A ramp leaves a filter of unit gain at 0 Hz delayed by the group delay there: the analog
  // prototype's Σ_k 1/Q_k / ω_c (2 sin(π/8) + 2 sin(3π/8) = 2.6131 for n = 4), ω_c pre-warped to
  // 2 fs tan(π f_c/fs) (the bilinear map's slope at 0 Hz is 1).
  const double fs = 1000, fc = 20;
  const double tau = (2 * std::sin(kPi / 8) + 2 * std::sin(3 * kPi / 8)) / (2 * fs * std::tan(kPi * fc / fs));
  EXPECT_NEAR(tau, 0.020767, 1e-6);
  Butterworth lp = Butterworth::low_pass(4, fc, fs);
  double y = 0;
  for (int j = 0; j <= 2000; ++j) y = lp.filter(static_cast<double>(j) / fs);
  EXPECT_NEAR(y, 2.0 - tau, 1e-9);
}

TEST(SafetyStatistics, SlidingMeansAndTheirPercentileByHand) {
  // 100 m/s at 1 kHz: 0.1 m a sample, 2 m windows of 20 samples taken every 5. Y/Q = 0.1 + a sine of
  // 2 m wavelength (its 2 m mean 0) + 0.3 over samples 500 … 519: the means starting at 500 read 0.4,
  // at 495 and 505 0.325, at 490 and 510 0.25, at 485 and 515 0.175, all others 0.1. Of the
  // (2000 − 20)/5 + 1 = 397 means the 99.85 % percentile lies at rank 0.9985 · 396 = 395.406:
  // 0.325 + 0.406 · (0.4 − 0.325) = 0.35545.
  const double fs = 1000, V = 100, Q = 1e5;
  std::vector<double> Y, Qs(2000, Q);
  for (int j = 0; j < 2000; ++j)
    Y.push_back(Q * (0.1 + 0.05 * std::sin(2 * kPi * j / 20) + (j >= 500 && j < 520 ? 0.3 : 0.0)));
  const WheelSafety w = wheel_safety(Y, Qs, Q, fs, V);
  EXPECT_NEAR(w.max_yq_2m, 0.4, 1e-12);
  EXPECT_NEAR(w.yq_at, 0.5, 1e-12);
  EXPECT_NEAR(w.yq_2m_p9985, 0.325 + 0.406 * 0.075, 1e-12);
}

TEST(SafetyStatistics, WheelForcePercentileOfASine) {
  // Q = Q0 + A sin(2π · 0.5 Hz t), ten whole cycles at 2 kHz, far below 20 Hz (gain 1 − 10⁻¹²). A sine
  // exceeds A u a fraction (π − 2 asin u)/(2π) of the time: 0.15 % at u = cos(0.0015 π) = 0.9999889.
  const double fs = 2000, Q0 = 80e3, A = 20e3;
  const std::size_t n = 40000;
  WheelForceAccumulator acc(fs, 50, n);
  for (std::size_t j = 0; j < n; ++j) acc.add(0, Q0 + A * std::sin(2 * kPi * 0.5 * static_cast<double>(j) / fs), false);
  const WheelForces f = acc.result();
  const double gain = butterworth_low_pass_gain(4, 20, 0.5, fs);
  EXPECT_NEAR(f.q_p9985, Q0 + A * gain * std::cos(0.0015 * kPi), 2e-5 * A);
  EXPECT_NEAR(f.q_max, Q0 + A * gain, 1e-5 * A);
  EXPECT_TRUE(std::isnan(f.q_qst));  // no sample on an arc
  EXPECT_EQ(f.arc_values, 0u);
}

TEST(SafetyStatistics, QuasiStaticMedianOnTheArc) {
  // On the arc (the samples after 10 s): Q = Qc + A sin(2π · 0.1 Hz t) for 60 s, then Qc + S (S > 2A)
  // with the same sine for 40 s; taken every 0.5 m at 50 m/s (every 10 ms, 1000 values a cycle). The
  // median lies in the first part at its 0.5/0.6 = 5/6 quantile: a sine exceeds A u a sixth of the
  // time at asin u = π/2 − π/6, u = √3/2. (The mean would be Qc + 0.4 S.) Before the arc Q is
  // 10 times larger: not counted (its step settled a second before the arc). Y = −Q/4 the same way.
  const double fs = 1000, V = 50, Qc = 70e3, A = 10e3, S = 40e3;
  const std::size_t n = 110000;
  WheelForceAccumulator acc(fs, V, n);
  for (std::size_t j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) / fs - 10;
    const double q = t < -1 ? 10 * Qc : Qc + A * std::sin(2 * kPi * 0.1 * t) + (t >= 60 ? S : 0.0);
    acc.add(-q / 4, q, t >= 0);
  }
  const WheelForces f = acc.result();
  EXPECT_EQ(f.arc_values, 10000u);
  EXPECT_NEAR(f.q_qst, Qc + A * std::sqrt(3.0) / 2, 2e-3 * A);
  // Y = −Q/4: its median the lower half's, at the first part's 1/6 quantile.
  EXPECT_NEAR(f.y_qst, -(Qc + A * std::sqrt(3.0) / 2) / 4, 2e-3 * A / 4);
  EXPECT_NEAR(median({3, 1, 2}), 2, 0);
  EXPECT_NEAR(median({4, 1, 3, 2}), 2.5, 1e-15);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(SafetyStatistics, UnloadingRate) {
  EXPECT_NEAR(unloading_rate(30e3, 70e3), 0.4, 1e-15);
  EXPECT_NEAR(unloading_rate(70e3, 30e3), 0.4, 1e-15);
  EXPECT_EQ(unloading_rate(-5e3, 50e3), 1.0);  // a wheel off its rail
  EXPECT_EQ(unloading_rate(0, 0), 1.0);
  // Q_l,r = Q̄ ∓ ΔQ sin(2π · 1 Hz t): ΔQ/Q̄ = 0.3 |sin|, its largest 0.3 at the sine's peaks (the 20 Hz
  // low pass's gain at 1 Hz: 1 − 2·10⁻¹¹). A differential 60 Hz of ΔQ₂ = 0.2 Q̄ added: the low pass
  // keeps its gain there of it, 1/sqrt(1 + (tan(0.03π)/tan(0.01π))⁸) = 1/sqrt(1 + 3.00792⁸) = 0.012215.
  const double fs = 2000, Qm = 80e3;
  const std::size_t n = 8000;
  UnloadingRateAccumulator clean(fs, n), noisy(fs, n);
  for (std::size_t j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) / fs;
    const double d = 0.3 * Qm * std::sin(2 * kPi * t), d2 = 0.2 * Qm * std::sin(2 * kPi * 60 * t);
    clean.add(Qm - d, Qm + d);
    noisy.add(Qm - d - d2, Qm + d + d2);
  }
  const double g1 = butterworth_low_pass_gain(4, 20, 1, fs), g60 = butterworth_low_pass_gain(4, 20, 60, fs);
  EXPECT_NEAR(g60, 0.012215, 1e-6);
  const UnloadingRate c = clean.result(), u = noisy.result();
  EXPECT_NEAR(c.max, 0.3 * g1, 1e-6);
  // The sine's peaks are 0.5 s apart; the largest is one of them, delayed by the filter (a few ms).
  EXPECT_NEAR(std::fmod(c.at, 0.5), 0.25, 0.03);
  EXPECT_GT(u.max, 0.3 * g1 - 0.2 * g60 - 1e-6);
  EXPECT_LT(u.max, 0.3 * g1 + 0.2 * g60 + 1e-6);
  EXPECT_LE(u.p9985, u.max);
}

TEST(SafetyStatistics, WheelsFilteredOnceGiveWhatEachAccumulatorGives) {
  // Four wheels as two wheelsets, listed out of order ((2, 0) and (1, 3)), with forces of different
  // sines and an arc entered at 1.5 s: the shared low pass must give each wheel's statistics and each
  // wheelset's unloading rate bit for bit as a WheelForceAccumulator per wheel and an
  // UnloadingRateAccumulator per wheelset filtering their own copies. Twice: a record longer than the
  // filters' start (50 ms) and one shorter, filtered at the end.
  const double fs = 2000, V = 50;
  for (const std::size_t n : {std::size_t{6000}, std::size_t{60}}) {
    const std::vector<std::pair<std::size_t, std::size_t>> pairs{{2, 0}, {1, 3}};
    LowPassedWheelForces shared(4, pairs, fs, V, n);
    std::vector<WheelForceAccumulator> wheels(4, WheelForceAccumulator(fs, V, n));
    std::vector<UnloadingRateAccumulator> sets(2, UnloadingRateAccumulator(fs, n));
    double Y[4], Q[4];
    char arc[4];
    for (std::size_t j = 0; j < n; ++j) {
      const double t = static_cast<double>(j) / fs;
      for (std::size_t w = 0; w < 4; ++w) {
        const double k = static_cast<double>(w + 1);
        Q[w] = 70e3 + 8e3 * std::sin(2 * kPi * 1.3 * k * t) + 3e3 * std::sin(2 * kPi * 45 * t + k);
        Y[w] = 5e3 * std::cos(2 * kPi * 0.7 * k * t) - 1e3 * k;
        arc[w] = t + 0.1 * k >= 1.5;
        wheels[w].add(Y[w], Q[w], arc[w] != 0);
      }
      for (std::size_t s = 0; s < 2; ++s) sets[s].add(Q[pairs[s].first], Q[pairs[s].second]);
      shared.add(Y, Q, arc);
    }
    shared.finish();
    for (std::size_t w = 0; w < 4; ++w) {
      const WheelForces a = shared.wheel(w), b = wheels[w].result();
      EXPECT_EQ(a.q_p9985, b.q_p9985) << n << " " << w;
      EXPECT_EQ(a.q_max, b.q_max) << n << " " << w;
      EXPECT_EQ(a.arc_values, b.arc_values) << n << " " << w;
      if (n > 1000) {
        EXPECT_GT(a.arc_values, 0u);
        EXPECT_EQ(a.y_qst, b.y_qst) << w;
        EXPECT_EQ(a.q_qst, b.q_qst) << w;
      }
    }
    for (std::size_t s = 0; s < 2; ++s) {
      const UnloadingRate a = shared.wheelset(s), b = sets[s].result();
      EXPECT_EQ(a.max, b.max) << n << " " << s;
      EXPECT_EQ(a.at, b.at) << n << " " << s;
      EXPECT_EQ(a.p9985, b.p9985) << n << " " << s;
      if (n > 1000) {
        EXPECT_GT(a.max, 0.05);  // the wheels' sines apart: not a trivial rate
      }
    }
  }
}

TEST(SafetyStatistics, FiltersStartOnTheFirstPeriodsMeanNotOneInstant) {
  // Equal wheels at 80 kN but for the first sample of the left one, 0 (one instant's spike). Started on
  // that sample the low pass would read ΔQ/Q̄ = 1 at the start; started on the mean of the first 50 ms
  // (100 samples at 2 kHz: 79.2 kN) it reads the spike's filtered share only (the impulse response
  // peaks near 2π · 20/2000 · 0.4 = 2.5 % of the spike) over the start's 1 % offset: ΔQ/Q̄ a little
  // over 0.01, well below 0.05.
  const double fs = 2000, Qm = 80e3;
  UnloadingRateAccumulator u(fs, 4000);
  for (int j = 0; j < 4000; ++j) u.add(j == 0 ? 0.0 : Qm, Qm);
  EXPECT_LT(u.result().max, 0.05);
  // A record shorter than the start's period: filtered at result(), from the mean of what there is.
  UnloadingRateAccumulator short_record(fs, 10);
  for (int j = 0; j < 10; ++j) short_record.add(60e3, 100e3);
  EXPECT_NEAR(short_record.result().max, 0.25, 1e-12);
  EXPECT_NEAR(short_record.result().p9985, 0.25, 1e-12);
}

TEST(SafetyStatistics, BandPassedAcceleration) {
  // a = 5 (a constant: removed, no transient) + w(t) sin(2π · 2 Hz t) + 0.5 sin(2π · 40 Hz t), 120 s at
  // 200 Hz, w rising smoothly from 0 to 1 over the first 10 s (so that the high pass's start leaves
  // the peaks alone): the 0.4 … 10 Hz band keeps G(2 Hz) = 0.9999 of the first sine and
  // 0.5 G(40 Hz) = 0.0011 of the second. r.m.s. sqrt(G₂² mean(w² sin²) + (0.5 G₄₀)²/2); 99.85 %:
  // G₂ cos(0.0015 π) to the second's amplitude.
  const double fs = 200;
  const std::size_t n = 24000;
  BandAccelerationAccumulator acc(fs, n), pair(fs, n, 2);
  double sum_sq = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) / fs, w = t < 10 ? (1 - std::cos(kPi * t / 10)) / 2 : 1.0;
    const double s = w * std::sin(2 * kPi * 2 * t);
    sum_sq += s * s;
    acc.add(5 + s + 0.5 * std::sin(2 * kPi * 40 * t));
    // Two channels of one bank: the same signal, and it times −2 (exact, as every step of a linear filter).
    const double both[2] = {5 + s + 0.5 * std::sin(2 * kPi * 40 * t), -2 * (5 + s + 0.5 * std::sin(2 * kPi * 40 * t))};
    pair.add(both);
  }
  const auto G = [&](double f) { return butterworth_high_pass_gain(4, 0.4, f, fs) * butterworth_low_pass_gain(4, 10, f, fs); };
  const double g2 = G(2), g40 = 0.5 * G(40);
  EXPECT_GT(g2, 0.999);
  EXPECT_LT(g40, 3e-3);
  const BandAcceleration a = acc.result();
  EXPECT_NEAR(a.rms, std::sqrt(g2 * g2 * sum_sq / static_cast<double>(n) + g40 * g40 / 2), 1e-3);
  EXPECT_NEAR(a.p9985, g2 * std::cos(0.0015 * kPi), g40 + 1e-3);
  EXPECT_NEAR(a.p0015, -g2 * std::cos(0.0015 * kPi), g40 + 1e-3);
  const BandAcceleration b0 = pair.result(0), b1 = pair.result(1);
  EXPECT_EQ(b0.p0015, a.p0015);
  EXPECT_EQ(b0.p9985, a.p9985);
  EXPECT_EQ(b0.rms, a.rms);
  EXPECT_EQ(b1.p9985, -2 * a.p0015);
  EXPECT_EQ(b1.p0015, -2 * a.p9985);
  EXPECT_EQ(b1.rms, 2 * a.rms);
}

}  // namespace
}  // namespace hstdyn

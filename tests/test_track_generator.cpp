// Profile interpolation, irregularity synthesis (PSD, RMS, determinism, rails), run-in taper and the
// measured-profile CSV.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "hstdyn/analysis/spectral.hpp"
#include "hstdyn/core/input_error.hpp"
#include "hstdyn/io/measured_track.hpp"
#include "hstdyn/track/irregularity.hpp"
#include "hstdyn/track/track.hpp"

using hstdyn::InputError;
using hstdyn::track::find_spectrum;
using hstdyn::track::Irregularity;
using hstdyn::track::Profile;

namespace {

constexpr double pi = std::numbers::pi;

double dbl(std::size_t i) { return static_cast<double>(i); }

double simpson_log(const std::function<double(double)>& f, double a, double b, int intervals = 4000) {
  const double ua = std::log(a), ub = std::log(b), h = (ub - ua) / intervals;
  double sum = 0;
  for (int i = 0; i <= intervals; ++i) {
    const double n = std::exp(ua + h * i);
    sum += ((i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * f(n) * n;
  }
  return sum * h / 3.0;
}

double rms(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return std::sqrt(s / static_cast<double>(x.size()));
}

std::vector<double> combine(const Profile& a, const Profile& b, double ca, double cb) {
  auto x = a.samples();
  const auto y = b.samples();
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = ca * x[i] + cb * y[i];
  return x;
}

std::filesystem::path temp_dir() {
  const auto d = std::filesystem::temp_directory_path() /
                 ("hstdyn_track_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

// ---------------------------------------------------------------- Profile

TEST(Profile, DefaultIsFlatZero) {
  const Profile p;
  for (double s : {-1e6, 0.0, 0.37, 1e9}) EXPECT_EQ(p(s), 0.0);
  EXPECT_EQ(p.slope(0.5), 0.0);
}

TEST(Profile, ReproducesLinearExactlyAndClampsOutside) {
  std::vector<double> z(101);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = 0.3 - 0.02 * (5.0 + 0.25 * dbl(i));
  const Profile p(5.0, 0.25, z);
  EXPECT_DOUBLE_EQ(p.s_end(), 30.0);
  for (double s = 5.0; s <= 30.0; s += 0.0917) {
    EXPECT_NEAR(p(s), 0.3 - 0.02 * s, 1e-15);
    EXPECT_NEAR(p.slope(s), -0.02, 1e-13);
  }
  EXPECT_EQ(p(-100.0), z.front());
  EXPECT_EQ(p(1e3), z.back());
}

// sin(πs/L) has zero curvature at both ends, so the natural end conditions are exact and the
// interpolation error is O(h⁴): halving h divides it by ≈ 16.
TEST(Profile, SineFourthOrder) {
  const double len = 10.0;
  const auto max_err = [&](std::size_t intervals) {
    const double h = len / static_cast<double>(intervals);
    std::vector<double> z(intervals + 1);
    for (std::size_t i = 0; i <= intervals; ++i) z[i] = std::sin(pi * h * dbl(i) / len);
    const Profile p(0.0, h, z);
    double e = 0;
    for (double s = 0; s <= len; s += h / 7.3) e = std::max(e, std::abs(p(s) - std::sin(pi * s / len)));
    return e;
  };
  const double e1 = max_err(20), e2 = max_err(40);
  EXPECT_LT(e1, 1e-5);
  EXPECT_GT(e1 / e2, 13.0);
  EXPECT_LT(e1 / e2, 19.0);
}

TEST(Profile, FirstDerivativeContinuousAtKnots) {
  std::vector<double> z(50);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::cos(1.7 * dbl(i)) + 0.1 * dbl((i * 7919) % 13);
  const double h = 0.05;
  const Profile p(0.0, h, z);
  for (std::size_t i = 1; i + 1 < z.size(); ++i) {
    const double s = h * dbl(i), eps = 1e-10 * h;
    // a kinked (e.g. piecewise-linear) interpolant would jump by O(1/h) here
    EXPECT_NEAR(p.slope(s - eps), p.slope(s + eps), 1e-6) << i;
    EXPECT_NEAR(p(s), z[i], 1e-14);
    // slope agrees with a central difference of the values
    const double d = 1e-5 * h;
    EXPECT_NEAR(p.slope(s + 0.3 * h), (p(s + 0.3 * h + d) - p(s + 0.3 * h - d)) / (2 * d), 1e-4);
  }
}

// ---------------------------------------------------------------- generator

namespace {
constexpr double ds = 0.05;
constexpr std::size_t big = 1 << 18;  // 13.1 km at 5 cm
const double s_last = ds * (big - 1);
}  // namespace

// The mean square of a record of length L of a stationary Gaussian profile with one-sided PSD S
// scatters about ∫S dn with variance (1/L)∫S² dn (from Var = (2/L)∫R(τ)² dτ and Parseval). Over
// several seeds the mean of the records' mean squares must lie within 4 of its standard deviations
// of ∫S dn, both integrals taken over the band by Simpson's rule.
TEST(Generator, MeanSquareMatchesIntegralOfPsd) {
  constexpr int seeds = 6;
  for (const char* name : {"paper", "german-high", "fra-4", "china-trunk", "china-high-speed"}) {
    const auto& sp = find_spectrum(name);
    const double lmin = std::max(2.0, 1.0 / sp.n_hi), lmax = std::min(120.0, 1.0 / sp.n_lo);
    const double n1 = 1.0 / lmax, n2 = 1.0 / lmin, length = s_last;
    // Each seed's track is generated once and serves the four components.
    std::vector<Irregularity> tracks;
    for (int k = 0; k < seeds; ++k) {
      tracks.push_back(hstdyn::track::generate(sp, lmin, lmax, 11 + k, 0.0, s_last, ds));
      ASSERT_EQ(tracks.back().left_vertical.size(), big);
    }
    const auto squared = [](const std::function<double(double)>& f) {
      return std::function<double(double)>([f](double n) { return f(n) * f(n); });
    };
    const auto check = [&](const char* what, const std::function<double(double)>& psd, auto sample) {
      if (!psd) return;
      const double var = simpson_log(psd, n1, n2);
      const double sd = std::sqrt(simpson_log(squared(psd), n1, n2) / (length * seeds));
      double ms = 0;
      for (const Irregularity& irr : tracks) {
        const double r = rms(sample(irr));
        ms += r * r / seeds;
      }
      std::printf("%s %s: mean square / integral = %.4f, standard deviation %.4f\n", name, what, ms / var, sd / var);
      EXPECT_NEAR(ms, var, 4 * sd) << name << " " << what << ": mean square " << ms << ", integral " << var
                                   << ", standard deviation of the estimate " << sd;
    };
    check("vertical", sp.vertical,
          [](const Irregularity& i) { return combine(i.left_vertical, i.right_vertical, 0.5, 0.5); });
    check("cross level", sp.cross_level,
          [](const Irregularity& i) { return combine(i.left_vertical, i.right_vertical, 1.0, -1.0); });
    check("alignment", sp.lateral,
          [](const Irregularity& i) { return combine(i.left_lateral, i.right_lateral, 0.5, 0.5); });
    check("gauge", sp.gauge,
          [](const Irregularity& i) { return combine(i.left_lateral, i.right_lateral, 1.0, -1.0); });
    const Irregularity& irr = tracks.front();
    if (!sp.cross_level) {
      EXPECT_EQ(irr.left_vertical.samples(), irr.right_vertical.samples()) << name;
    }
    if (!sp.gauge) {
      EXPECT_EQ(irr.left_lateral.samples(), irr.right_lateral.samples()) << name;
    } else {
      EXPECT_NE(irr.left_lateral.samples(), irr.right_lateral.samples()) << name;
    }
  }
}

// A seed names one track: intervals of different lengths and starts (runs of other speeds and
// durations) give the same samples where they overlap, to the bit.
TEST(Generator, IntervalsOfOneSeedAgreeWhereTheyOverlap) {
  const auto& sp = find_spectrum("german-high");
  const auto a = hstdyn::track::generate(sp, 2.0, 120.0, 3, -1234.5, 250.0, ds);
  const auto b = hstdyn::track::generate(sp, 2.0, 120.0, 3, -300.0, 9000.0, ds);
  const double lo = std::max(a.left_vertical.s0(), b.left_vertical.s0());
  const double hi = std::min(a.left_vertical.s_end(), b.left_vertical.s_end());
  ASSERT_GT(hi - lo, 500.0);
  const auto ia = static_cast<std::size_t>(std::llround((lo - a.left_vertical.s0()) / ds));
  const auto ib = static_cast<std::size_t>(std::llround((lo - b.left_vertical.s0()) / ds));
  const auto count = static_cast<std::size_t>(std::llround((hi - lo) / ds)) + 1;
  for (auto [pa, pb] : {std::pair{&a.left_vertical, &b.left_vertical}, std::pair{&a.right_vertical, &b.right_vertical},
                        std::pair{&a.left_lateral, &b.left_lateral}, std::pair{&a.right_lateral, &b.right_lateral}}) {
    const auto za = pa->samples(), zb = pb->samples();
    for (std::size_t k = 0; k < count; ++k) ASSERT_EQ(za[ia + k], zb[ib + k]) << "sample " << k;
  }
  // The grid is global: both start on a multiple of the spacing.
  EXPECT_DOUBLE_EQ(a.left_vertical.s0(), -1234.5);
  EXPECT_DOUBLE_EQ(b.left_vertical.s0(), -300.0);
}

// Welch PSD of the generated profile against the target. nperseg = 2^14 (819 m), 50 % overlap:
// K = 31 segments, so one Welch bin scatters by ≈ 1/sqrt(0.9 K) ≈ 19 %; averaging ≥ 10 bins per
// log band (5 bands) brings that to ≤ 6 %, and ±25 % is > 4 σ. Bands stay a factor 2 inside the band edges,
// where the window's leakage across the cut-offs is negligible.
TEST(Generator, WelchPsdMatchesTarget) {
  for (const char* name : {"paper", "german-high", "china-high-speed"}) {
    const auto& sp = find_spectrum(name);
    const double lmin = 2.0, lmax = 120.0;
    const Irregularity irr = hstdyn::track::generate(sp, lmin, lmax, 5, 0.0, s_last, ds);
    const auto pairs = {std::pair{combine(irr.left_vertical, irr.right_vertical, 0.5, 0.5), sp.vertical},
                        std::pair{combine(irr.left_vertical, irr.right_vertical, 1.0, -1.0), sp.cross_level},
                        std::pair{combine(irr.left_lateral, irr.right_lateral, 0.5, 0.5), sp.lateral},
                        std::pair{combine(irr.left_lateral, irr.right_lateral, 1.0, -1.0), sp.gauge}};
    for (const auto& [x, target] : pairs) {
      if (!target) continue;
      const std::size_t nper = 1 << 14;
      const auto p = hstdyn::analysis::welch(x, 1.0 / ds, nper, nper / 2);
      const double lo = 2.0 / lmax, hi = 0.5 / lmin;
      const int bands = 5;
      for (int b = 0; b < bands; ++b) {
        const double f0 = lo * std::pow(hi / lo, double(b) / bands), f1 = lo * std::pow(hi / lo, double(b + 1) / bands);
        double est = 0, tgt = 0;
        int count = 0;
        for (std::size_t k = 1; k < p.frequency.size(); ++k) {
          if (p.frequency[k] < f0 || p.frequency[k] >= f1) continue;
          est += p.value[k];
          tgt += target(p.frequency[k]);
          ++count;
        }
        ASSERT_GE(count, 10);
        EXPECT_NEAR(est / tgt, 1.0, 0.25) << name << " band " << f0 << "-" << f1 << " cycles/m";
      }
      // Above 1/λmin nothing was synthesized: the estimate is far below the spectrum there.
      double above = 0, tgt_above = 0;
      for (std::size_t k = 1; k < p.frequency.size(); ++k) {
        if (p.frequency[k] > 1.4 / lmin && p.frequency[k] < 2.0 / lmin) {
          above += p.value[k];
          tgt_above += target(p.frequency[k]);
        }
      }
      EXPECT_LT(above, 1e-3 * tgt_above) << name;
    }
  }
}

// The rails are the components: left − right lateral is the gauge realisation and (left + right)/2
// the alignment, each drawn from its own stream, so that removing the gauge from the spectrum
// leaves the vertical profiles bit for bit and the alignment to rounding, and a spectrum with only
// a gauge gives exactly the same gauge.
TEST(Generator, LateralRailsAreAlignmentPlusMinusHalfTheGauge) {
  for (const char* name : {"german-high", "china-high-speed"}) {
    const auto& sp = find_spectrum(name);
    ASSERT_TRUE(sp.gauge && sp.lateral) << name;
    hstdyn::track::Spectrum no_gauge = sp, gauge_only = sp;
    no_gauge.gauge = {};
    gauge_only.vertical = {};
    gauge_only.cross_level = {};
    gauge_only.lateral = {};
    const auto full = hstdyn::track::generate(sp, 2.0, 120.0, 21, -50.0, 3000.0, ds);
    const auto a = hstdyn::track::generate(no_gauge, 2.0, 120.0, 21, -50.0, 3000.0, ds);
    const auto g = hstdyn::track::generate(gauge_only, 2.0, 120.0, 21, -50.0, 3000.0, ds);
    EXPECT_EQ(full.left_vertical.samples(), a.left_vertical.samples()) << name;
    EXPECT_EQ(full.right_vertical.samples(), a.right_vertical.samples()) << name;
    EXPECT_EQ(a.left_lateral.samples(), a.right_lateral.samples()) << name;
    const auto fl = full.left_lateral.samples(), fr = full.right_lateral.samples();
    const auto al = a.left_lateral.samples(), gl = g.left_lateral.samples(), gr = g.right_lateral.samples();
    ASSERT_EQ(fl.size(), gl.size());
    const double scale = rms(al) + rms(gl);
    ASSERT_GT(rms(gl), 0.01 * rms(al)) << name;  // the gauge is there, not zero
    double cross = 0;
    for (std::size_t i = 0; i < fl.size(); ++i) {
      EXPECT_EQ(gl[i], -gr[i]) << name << " " << i;  // no alignment: the rails move apart symmetrically
      EXPECT_NEAR(0.5 * (fl[i] + fr[i]), al[i], 1e-14 * scale) << name << " " << i;
      EXPECT_NEAR(fl[i] - fr[i], gl[i] - gr[i], 1e-14 * scale) << name << " " << i;
      cross += al[i] * (gl[i] - gr[i]);
    }
    // Independent phases: alignment and gauge uncorrelated.
    EXPECT_LT(std::abs(cross / dbl(fl.size())), 0.1 * rms(al) * 2 * rms(gl)) << name;
  }
}

// Realisations of earlier versions stay as they were (their runs are compared across versions):
// samples that the version before the gauge existed wrote for seed 1, band 3 … 120 m, Δs = 5 cm.
TEST(Generator, EarlierRealisationsUnchanged) {
  struct Pin {
    const char* spectrum;
    double s, left, right, lateral;
  };
  const Pin pins[] = {
      {"paper", 100, 0.000341702146162112, 0.000341702146162112, 0},
      {"paper", 200, 0.003667798470653562, 0.003667798470653562, 0},
      {"paper", 300, 0.0007550892258029207, 0.0007550892258029207, 0},
      {"german-high", 100, 4.022014054929778e-05, -0.002489224291603357, 0.0015092393636781925},
      {"german-high", 200, 0.0030556598171175495, 0.006884954881500864, -0.0030590657762331},
      {"german-high", 300, -0.004416392243094914, 0.0029624584927520022, -0.0015356817612281561},
  };
  for (const Pin& p : pins) {
    const auto irr = hstdyn::track::generate(find_spectrum(p.spectrum), 3.0, 120.0, 1, -135.0, 404.0, ds);
    const auto i = static_cast<std::size_t>(std::llround((p.s - irr.left_vertical.s0()) / ds));
    const auto tol = [](double v) { return 1e-13 * std::abs(v) + 1e-20; };
    EXPECT_NEAR(irr.left_vertical.samples()[i], p.left, tol(p.left)) << p.spectrum << " " << p.s;
    EXPECT_NEAR(irr.right_vertical.samples()[i], p.right, tol(p.right)) << p.spectrum << " " << p.s;
    const double alignment = 0.5 * (irr.left_lateral.samples()[i] + irr.right_lateral.samples()[i]);
    EXPECT_NEAR(alignment, p.lateral, tol(p.lateral)) << p.spectrum << " " << p.s;
  }
}

TEST(Generator, DeterministicPerSeed) {
  const auto& sp = find_spectrum("german-low");
  const auto a = hstdyn::track::generate(sp, 2.0, 100.0, 77, 10.0, 2000.0, 0.05);
  const auto b = hstdyn::track::generate(sp, 2.0, 100.0, 77, 10.0, 2000.0, 0.05);
  const auto c = hstdyn::track::generate(sp, 2.0, 100.0, 78, 10.0, 2000.0, 0.05);
  EXPECT_EQ(a.left_vertical.samples(), b.left_vertical.samples());
  EXPECT_EQ(a.right_vertical.samples(), b.right_vertical.samples());
  EXPECT_EQ(a.left_lateral.samples(), b.left_lateral.samples());
  EXPECT_NE(a.left_vertical.samples(), c.left_vertical.samples());
  EXPECT_NE(a.left_lateral.samples(), c.left_lateral.samples());
  EXPECT_DOUBLE_EQ(a.left_vertical.s0(), 10.0);  // a multiple of the spacing: the grid's own sample
  EXPECT_DOUBLE_EQ(a.left_vertical.spacing(), 0.05);
  EXPECT_GE(a.left_vertical.s_end(), 2000.0);
  // The three components use independent phases: vertical and alignment are uncorrelated.
  const auto v = a.left_vertical.samples(), l = a.left_lateral.samples();
  double cross = 0;
  for (std::size_t i = 0; i < v.size(); ++i) cross += v[i] * l[i];
  EXPECT_LT(std::abs(cross / dbl(v.size())), 0.1 * rms(v) * rms(l));
}

TEST(Generator, BadArgumentsNameTheKey) {
  const auto& sp = find_spectrum("paper");
  const auto key_of = [&](double lmin, double lmax, double spacing) {
    try {
      hstdyn::track::generate(sp, lmin, lmax, 1, 0.0, 100.0, spacing);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("none");
  };
  EXPECT_EQ(key_of(0.0, 100.0, 0.01), "track.lambda_min_m");
  EXPECT_EQ(key_of(-2.0, 100.0, 0.01), "track.lambda_min_m");
  EXPECT_EQ(key_of(20.0, 10.0, 0.01), "track.lambda_max_m");
  EXPECT_EQ(key_of(2.0, 2.0, 0.01), "track.lambda_max_m");
  EXPECT_EQ(key_of(2.0, 100.0, 0.26), "track.spacing_m");
  EXPECT_EQ(key_of(2.0, 100.0, 0.0), "track.spacing_m");
  EXPECT_EQ(key_of(2.0, 100.0, 0.25), "none");
}

TEST(Generator, RuninTaper) {
  auto irr = hstdyn::track::generate(find_spectrum("german-high"), 2.0, 100.0, 3, 0.0, 1000.0, 0.05);
  const Irregularity orig = irr;
  const double s_start = 100.0, len = 50.0;
  hstdyn::track::apply_runin_taper(irr, s_start, len);
  for (const auto& [p, q] : {std::pair{&irr.left_vertical, &orig.left_vertical},
                             std::pair{&irr.right_vertical, &orig.right_vertical},
                             std::pair{&irr.left_lateral, &orig.left_lateral}}) {
    const auto z = p->samples(), z0 = q->samples();
    for (std::size_t i = 0; i < z.size(); ++i) {
      const double s = 0.05 * dbl(i);
      if (s <= s_start - 1e-9) {
        EXPECT_EQ(z[i], 0.0);
      } else if (s >= s_start + len + 1e-9) {
        EXPECT_EQ(z[i], z0[i]);
      }
    }
    EXPECT_EQ((*p)(50.0), 0.0);  // between zero knots the spline is zero
    EXPECT_NEAR(z[2500], 0.5 * z0[2500], 1e-12 * std::abs(z0[2500]) + 1e-18);  // s = 125: w = 1/2
  }
}

// ---------------------------------------------------------------- CSV

TEST(MeasuredCsv, WriteThenReadRoundTrips) {
  const auto dir = temp_dir();
  const auto irr = hstdyn::track::generate(find_spectrum("german-high"), 2.0, 50.0, 9, 0.0, 200.0, 0.05);
  const auto file = dir / "profile.csv";
  {
    std::ofstream out(file, std::ios::binary);
    out << hstdyn::track::to_csv(irr, 0.0, 200.0, 0.05);
  }
  const auto back = hstdyn::track::read_measured_csv(file);
  ASSERT_EQ(back.left_vertical.size(), 4001u);
  EXPECT_EQ(back.left_vertical.s0(), 0.0);
  EXPECT_NEAR(back.left_vertical.spacing(), 0.05, 1e-15);
  const auto check = [&](const Profile& got, const Profile& want) {
    const auto z = got.samples();
    for (std::size_t i = 0; i < z.size(); ++i) ASSERT_EQ(z[i], want(0.05 * static_cast<double>(i))) << i;
  };
  check(back.left_vertical, irr.left_vertical);
  check(back.right_vertical, irr.right_vertical);
  check(back.left_lateral, irr.left_lateral);
  check(back.right_lateral, irr.right_lateral);
  std::filesystem::remove_all(dir);
}

TEST(MeasuredCsv, ThreeColumnsGiveZeroLateral) {
  const auto dir = temp_dir();
  const auto file = dir / "m.csv";
  std::ofstream(file) << "distance_m,left_vertical_m,right_vertical_m\r\n0,1e-3,2e-3\r\n0.5,-1e-3,0\r\n1.0,0,0\r\n";
  const auto irr = hstdyn::track::read_measured_csv(file);
  EXPECT_EQ(irr.left_vertical.samples(), (std::vector<double>{1e-3, -1e-3, 0}));
  EXPECT_EQ(irr.right_vertical.samples(), (std::vector<double>{2e-3, 0, 0}));
  EXPECT_EQ(irr.left_lateral.samples(), (std::vector<double>{0, 0, 0}));
  EXPECT_DOUBLE_EQ(irr.left_vertical.spacing(), 0.5);
  std::filesystem::remove_all(dir);
}

// The lateral columns are the two rails, each kept as it is read (not averaged) by the reader and
// the Track the runs share.
TEST(MeasuredCsv, FiveColumnsKeepTheRailsApart) {
  const auto dir = temp_dir();
  const auto file = dir / "m5.csv";
  std::ofstream(file) << "distance_m,left_vertical_m,right_vertical_m,left_lateral_m,right_lateral_m\n"
                         "0,1e-3,2e-3,3e-4,-1e-4\n0.5,-1e-3,0,2e-4,5e-4\n1.0,0,1e-3,-4e-4,-6e-4\n";
  const hstdyn::track::Track track(hstdyn::track::read_measured_csv(file), {});
  const Irregularity& irr = track.irregularity();
  EXPECT_EQ(irr.left_lateral.samples(), (std::vector<double>{3e-4, 2e-4, -4e-4}));
  EXPECT_EQ(irr.right_lateral.samples(), (std::vector<double>{-1e-4, 5e-4, -6e-4}));
  EXPECT_EQ(irr.left_vertical.samples(), (std::vector<double>{1e-3, -1e-3, 0}));
  EXPECT_EQ(irr.right_vertical.samples(), (std::vector<double>{2e-3, 0, 1e-3}));
  EXPECT_EQ(hstdyn::track::to_csv(irr, 0.0, 1.0, 0.5),
            "distance_m,left_vertical_m,right_vertical_m,left_lateral_m,right_lateral_m\n"
            "0,0.001,0.002,3e-04,-1e-04\n0.5,-0.001,0,2e-04,5e-04\n1,0,0.001,-4e-04,-6e-04\n");
  std::filesystem::remove_all(dir);
}

TEST(MeasuredCsv, BadFilesNameTheLine) {
  const auto dir = temp_dir();
  const std::string h = "distance_m,left_vertical_m,right_vertical_m\n";
  struct Case { const char* what; std::string text; int line; };
  const std::vector<Case> cases = {
      {"wrong header", "distance,left,right\n0,0,0\n", 1},
      {"too few columns", h + "0,0,0\n0.1,0\n", 3},
      {"too many columns", h + "0,0,0\n0.1,0,0\n0.2,0,0,0\n", 4},
      {"not a number", h + "0,0,0\n0.1,0,0\n0.2,abc,0\n", 4},
      {"trailing junk", h + "0,0,0\n0.1,0,0.5mm\n", 3},
      {"nan", h + "0,0,0\n0.1,nan,0\n", 3},
      {"inf", h + "0,0,0\n0.1,0,inf\n", 3},
      {"not increasing", h + "0,0,0\n0.1,0,0\n0.1,0,0\n", 4},
      {"not uniform", h + "0,0,0\n0.1,0,0\n0.2,0,0\n0.3000001,0,0\n0.4,0,0\n", 5},
      {"empty field", h + "0,0,0\n0.1,,0\n", 3},
      {"one row", h + "0,0,0\n", 2},
      {"empty file", "", 0},
  };
  for (const auto& c : cases) {
    const auto file = dir / "bad.csv";
    std::ofstream(file, std::ios::binary | std::ios::trunc) << c.text;
    try {
      hstdyn::track::read_measured_csv(file);
      ADD_FAILURE() << c.what << ": no exception";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), c.line) << c.what << ": " << e.what();
      EXPECT_EQ(e.file(), file) << c.what;
    }
  }
  // Missing file and a file over 64 MiB (sparse, so cheap).
  EXPECT_THROW(hstdyn::track::read_measured_csv(dir / "missing.csv"), InputError);
  const auto huge = dir / "huge.csv";
  std::ofstream(huge) << h;
  std::filesystem::resize_file(huge, (64ull << 20) + 1);
  try {
    hstdyn::track::read_measured_csv(huge);
    ADD_FAILURE() << "huge file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("64 MiB"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

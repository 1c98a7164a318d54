// The mission's acceptance: a 5 mm fault on bearing 1 of the paper's vehicle at 350 km/h shows in the
// squared envelope spectrum of its axle box's vertical acceleration at the bearing's characteristic
// frequencies (seed paper, Sec. 3.1).
//
// The expected lines are computed here from the standard formulas (Harris & Kotzalas), not with the
// library's kinematics: with r = (Bd/Dpm)·cos α and fs = V/(2πR), FTF = fs/2·(1 − r),
// BPFO = Z·FTF, BPFI = Z·fs/2·(1 + r), BSF = Dpm/(2Bd)·fs·(1 − r²); a roller defect repeats at 2·BSF.
// Records: 8 s at 10 kHz, cut into 2 s segments overlapping by half (7 segments); the squared envelope
// spectrum of each (0.5 Hz bins) is averaged, so that the noise floor of a healthy bearing does not
// fluctuate into false lines (a single periodogram's bins scatter by a Rayleigh law: about 5% of them
// sit 6 dB above their median). Demodulation band 400–2000 Hz, around the axle box's modes
// (561–589 Hz) that the impacts ring. A line "stands out" when it is at least 6 dB above the median of
// the spectrum within ±20 Hz of it.
//
// Variants (docs/bearing-faults.md): a fault on another bearing, other widths, a defect away from the
// load-zone centre and other phases, other speeds. The characteristic frequencies depend on the speed
// alone, so the lines are where the formulas put them for that speed, and where the paper's lines at
// 350 km/h go in proportion to it; they are found in the faulty bearing's own axle box, far above the
// same line in any other. Their records are 4 s (3 segments): the lines stand 49 dB or more above
// the floor, so fewer averages leave them clear. The impulses themselves, taken out of the bearing
// force, come at the closed-form impact times of each fault (paper_impacts.hpp), with the angle,
// size F_T(ψ) and duration d/v that eqs. (2)-(4) give them.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hstdyn/io/simulation_inputs.hpp"
#include "hstdyn/analysis/spectral.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "paper_impacts.hpp"
#include "spectral_lines.hpp"
#include "test_support.hpp"

namespace hstdyn {
namespace {

constexpr double kBandLo = 400, kBandHi = 2000;

using test::Lines;

using Envelope = test::LineSpectrum;

Envelope envelope_of(const Scenario& sc) {
  test::MemorySink sink;
  make_simulation(sc).run(sink);
  const auto& a = sink["axlebox" + std::to_string(sc.faults.front().bearing) + "_az"];
  return test::averaged_envelope(a, sc.output.sample_rate, kBandLo, kBandHi);
}

Scenario fault_case(const std::string& type, double alpha_deg, double speed_kmh = 350) {
  return test::default_scenario({"fault.type=" + type, "fault.width_mm=5", "fault.bearing=1", "duration_s=8",
                                 "speed_kmh=" + std::to_string(speed_kmh),
                                 "vehicle.bearing.kinematic_contact_angle_deg=" + std::to_string(alpha_deg),
                                 "output.channels=[axlebox1_az]"});
}

// The paper's simulated lines at 350 km/h, 5 mm (Sec. 3.1).
constexpr double kPaperOuter = 307.60, kPaperInner = 398.10, kPaperRoller = 259.00;

class FaultRegression : public ::testing::TestWithParam<double> {};

TEST_P(FaultRegression, OuterRaceAtBpfoWithHarmonics) {
  const Scenario sc = fault_case("outer", GetParam());
  const Lines l = test::kinematic_lines(sc);
  const Envelope e = envelope_of(sc);
  const auto [f, amp] = e.peak(l.bpfo, 0.15 * l.bpfo);
  EXPECT_NEAR(f, l.bpfo, 0.005 * l.bpfo);
  EXPECT_TRUE(e.stands_out(l.bpfo)) << e.prominence_db(l.bpfo) << " dB";
  EXPECT_TRUE(e.stands_out(2 * l.bpfo)) << e.prominence_db(2 * l.bpfo) << " dB";
  EXPECT_TRUE(e.stands_out(3 * l.bpfo)) << e.prominence_db(3 * l.bpfo) << " dB";
  EXPECT_NEAR(f, kPaperOuter, 0.005 * kPaperOuter);
}

TEST_P(FaultRegression, InnerRaceAtBpfiWithShaftSidebands) {
  const Scenario sc = fault_case("inner", GetParam());
  const Lines l = test::kinematic_lines(sc);
  const Envelope e = envelope_of(sc);
  // The ±fs sidebands may be higher than the carrier: look for the carrier within ±2% (fs is 8.4%).
  const auto [f, amp] = e.peak(l.bpfi, 0.02 * l.bpfi);
  EXPECT_NEAR(f, l.bpfi, 0.005 * l.bpfi);
  EXPECT_TRUE(e.stands_out(l.bpfi)) << e.prominence_db(l.bpfi) << " dB";
  EXPECT_TRUE(e.stands_out(l.bpfi - l.fs)) << e.prominence_db(l.bpfi - l.fs) << " dB";
  EXPECT_TRUE(e.stands_out(l.bpfi + l.fs)) << e.prominence_db(l.bpfi + l.fs) << " dB";
  EXPECT_NEAR(f, kPaperInner, 0.005 * kPaperInner);
}

TEST_P(FaultRegression, RollerAtTwiceBsfWithCageSidebands) {
  const Scenario sc = fault_case("roller", GetParam());
  const Lines l = test::kinematic_lines(sc);
  const Envelope e = envelope_of(sc);
  const double f2 = 2 * l.bsf;
  const auto [f, amp] = e.peak(f2, 0.02 * f2);  // FTF sidebands sit 5.7% away
  EXPECT_NEAR(f, f2, 0.005 * f2);
  EXPECT_TRUE(e.stands_out(f2)) << e.prominence_db(f2) << " dB";
  EXPECT_TRUE(e.stands_out(f2 - l.ftf)) << e.prominence_db(f2 - l.ftf) << " dB";
  EXPECT_TRUE(e.stands_out(f2 + l.ftf)) << e.prominence_db(f2 + l.ftf) << " dB";
  EXPECT_NEAR(f, kPaperRoller, 0.005 * kPaperRoller);
}

INSTANTIATE_TEST_SUITE_P(KinematicContactAngle, FaultRegression, ::testing::Values(0.0, 10.0),
                         [](const ::testing::TestParamInfo<double>& p) { return "alpha" + std::to_string(static_cast<int>(p.param)); });

TEST(FaultRegressionHealthy, NoFaultLineStandsOut) {
  const Scenario sc = test::default_scenario({"bearing.model=linear", "fault.type=none", "duration_s=8",
                                              "output.channels=[axlebox1_az]"});
  const Lines l = test::kinematic_lines(sc);
  const Envelope e = envelope_of(sc);
  for (double f : {l.bpfo, 2 * l.bpfo, 3 * l.bpfo, l.bpfi, l.bpfi - l.fs, l.bpfi + l.fs, 2 * l.bsf,
                   2 * l.bsf - l.ftf, 2 * l.bsf + l.ftf})
    EXPECT_FALSE(e.stands_out(f)) << f << " Hz: " << e.prominence_db(f) << " dB";
}

TEST(FaultRegressionSpeed, LinesMoveWithSpeed) {
  for (const std::string type : {"outer", "inner", "roller"}) {
    const Scenario sc = fault_case(type, 0.0, 250);
    const Lines l = test::kinematic_lines(sc);
    const double target = type == "outer" ? l.bpfo : type == "inner" ? l.bpfi : 2 * l.bsf;
    const Envelope e = envelope_of(sc);
    const auto [f, amp] = e.peak(target, 0.02 * target);
    EXPECT_NEAR(f, target, 0.005 * target) << type;
    EXPECT_TRUE(e.stands_out(target)) << type << ": " << e.prominence_db(target) << " dB";
  }
}

// The impulses of the faulty bearing: its force less the linear spring-damper's part, computed here
// from the journal's and the box's motion, and less the static load, leaves the impulse train.
struct Impulse {
  double onset = 0, end = 0;  // first and last sample above 1 N, s
  double peak = 0;            // largest magnitude, N
  double angle = 0;           // direction at the peak, from +z towards +x, rad
};

std::string impulse_channels(int bearing) {
  const std::string j = std::to_string(bearing), w = std::to_string((bearing + 1) / 2);
  std::string out = "output.channels=[";
  for (const char* a : {"x", "z"})
    out += std::string("bearing") + j + "_f" + a + ",wheelset" + w + "_" + a + ",axlebox" + j + "_" + a + ",wheelset" + w +
           "_v" + a + ",axlebox" + j + "_v" + a + ",";
  out.back() = ']';
  return out;
}

// Runs sc into s (channels: impulse_channels) and returns the faulty bearing's impulses.
std::vector<Impulse> run_impulses(const Scenario& sc, test::MemorySink& s) {
  const Simulation sim = make_simulation(sc);
  sim.run(s);
  const int j = sc.faults.front().bearing;
  const std::string jb = std::to_string(j), wb = std::to_string((j + 1) / 2);
  const double Kb = sc.vehicle.bearing.kb, Cb = sc.vehicle.bearing.cb;
  const auto& F0 = sim.statics().bearing_force[static_cast<std::size_t>(j - 1)];
  auto part = [&](const std::string& a, double f0, std::size_t i) {
    return s["bearing" + jb + "_f" + a][i] - (f0 + Kb * (s["wheelset" + wb + "_" + a][i] - s["axlebox" + jb + "_" + a][i]) +
                                             Cb * (s["wheelset" + wb + "_v" + a][i] - s["axlebox" + jb + "_v" + a][i]));
  };
  // An impulse is a run of samples above 1 N (far above round-off).
  std::vector<Impulse> out;
  bool on = false;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    const double ix = part("x", F0.x(), i), iz = part("z", F0.z(), i), m = std::hypot(ix, iz);
    if (m > 1.0) {
      if (!on) out.push_back({s.time[i], s.time[i], 0, 0});
      Impulse& p = out.back();
      p.end = s.time[i];
      if (m > p.peak) p.peak = m, p.angle = std::atan2(ix, iz);
      on = true;
    } else {
      on = false;
    }
  }
  return out;
}

// Onsets of the impulses peaking above `threshold` (those at the load zone's edge are left out: a
// small half-sine crosses 1 N late).
std::vector<double> impulse_onsets(const Scenario& sc, double threshold) {
  test::MemorySink s;
  std::vector<double> onsets;
  for (const Impulse& p : run_impulses(sc, s))
    if (p.peak > threshold) onsets.push_back(p.onset);
  return onsets;
}

TEST(FaultRegressionImpacts, ImpactsComeAtTheKinematicIntervals) {
  const double rate = 100000;
  for (const std::string type : {"outer", "inner", "roller"}) {
    Scenario sc = test::default_scenario({"fault.type=" + type, "duration_s=0.5",
                                          "output.sample_rate_hz=" + std::to_string(rate), impulse_channels(1)});
    const Lines l = test::kinematic_lines(sc);
    const double T = type == "outer" ? 1 / l.bpfo : type == "inner" ? 1 / l.bpfi : 1 / (2 * l.bsf);
    const auto on = impulse_onsets(sc, 1000.0);  // N; the impulses peak at up to ~23 kN
    ASSERT_GT(on.size(), 20u) << type;
    double worst = 0;
    for (std::size_t i = 1; i < on.size(); ++i) {
      // Inner race and roller impacts skip the passes outside the load zone: whole multiples of T.
      const double periods = (on[i] - on[i - 1]) / T;
      EXPECT_GE(std::lround(periods), 1) << type;
      worst = std::max(worst, std::abs(on[i] - on[i - 1] - std::round(periods) * T));
    }
    // Onsets are seen at the samples: each interval is right to within one sample.
    EXPECT_LE(worst, 1.0 / rate + 1e-9) << type;
    // Over the record, the mean interval is right to far better than a sample.
    const double span_periods = std::round((on.back() - on.front()) / T);
    EXPECT_NEAR((on.back() - on.front()) / span_periods, T, 2.0 / rate / span_periods) << type;
  }
}


// ---------------------------------------------------------------------------------------------------
// Variants of the fault.

struct Variant {
  const char* name;
  const char* type;
  int bearing = 1;
  double width_mm = 5, speed_kmh = 350, position_deg = 0, phase_deg = 0;
};

Scenario variant_scenario(const Variant& v, std::vector<std::string> sets) {
  auto num = [](double x) { return std::to_string(x); };
  sets.insert(sets.begin(), {std::string("fault.type=") + v.type, "fault.bearing=" + std::to_string(v.bearing),
                             "fault.width_mm=" + num(v.width_mm), "speed_kmh=" + num(v.speed_kmh),
                             "fault.position_deg=" + num(v.position_deg), "fault.phase_deg=" + num(v.phase_deg)});
  return test::default_scenario(sets);
}

std::string variant_name(const ::testing::TestParamInfo<Variant>& p) { return p.param.name; }
void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

// Each fault's line and the two that come with it: the outer race's harmonics, the inner race's ±f_s
// sidebands, the roller's ±FTF sidebands.
struct FaultLines {
  double carrier, low, high;
  double paper;  // the paper's simulated line at 350 km/h (Sec. 3.1)
};

FaultLines fault_lines(const std::string& type, const Lines& l) {
  if (type == "outer") return {l.bpfo, 2 * l.bpfo, 3 * l.bpfo, kPaperOuter};
  if (type == "inner") return {l.bpfi, l.bpfi - l.fs, l.bpfi + l.fs, kPaperInner};
  return {2 * l.bsf, 2 * l.bsf - l.ftf, 2 * l.bsf + l.ftf, kPaperRoller};
}

// Every fault type on bearing 6 (right box of the third wheelset, on the rear bogie); widths on
// either side of the paper's 5 mm; a defect away from the load-zone centre and phases away from 0;
// speeds between and below the others.
constexpr Variant kLineVariants[] = {
    {.name = "Bearing6Outer", .type = "outer", .bearing = 6},
    {.name = "Bearing6Inner", .type = "inner", .bearing = 6},
    {.name = "Bearing6Roller", .type = "roller", .bearing = 6},
    {.name = "Width2mmOuter", .type = "outer", .width_mm = 2},
    {.name = "Width2mmInner", .type = "inner", .width_mm = 2},
    {.name = "Width2mmRoller", .type = "roller", .width_mm = 2},
    {.name = "Width10mmOuter", .type = "outer", .width_mm = 10},
    {.name = "Width10mmInner", .type = "inner", .width_mm = 10},
    {.name = "Width10mmRoller", .type = "roller", .width_mm = 10},
    {.name = "Position30Phase40Outer", .type = "outer", .position_deg = 30, .phase_deg = 40},
    {.name = "Phase90Inner", .type = "inner", .phase_deg = 90},
    {.name = "Phase120Roller", .type = "roller", .phase_deg = 120},
    {.name = "Speed200Outer", .type = "outer", .speed_kmh = 200},
    {.name = "Speed200Inner", .type = "inner", .speed_kmh = 200},
    {.name = "Speed200Roller", .type = "roller", .speed_kmh = 200},
    {.name = "Speed300Outer", .type = "outer", .speed_kmh = 300},
    {.name = "Speed300Inner", .type = "inner", .speed_kmh = 300},
    {.name = "Speed300Roller", .type = "roller", .speed_kmh = 300},
};

class FaultVariantLines : public ::testing::TestWithParam<Variant> {};

TEST_P(FaultVariantLines, InTheFaultyBoxAtTheCharacteristicFrequencies) {
  const Variant& v = GetParam();
  std::string boxes = "output.channels=[";
  for (int k = 1; k <= 8; ++k) boxes += "axlebox" + std::to_string(k) + "_az" + (k < 8 ? "," : "]");
  const Scenario sc = variant_scenario(v, {"duration_s=4", boxes});
  const FaultLines f = fault_lines(v.type, test::kinematic_lines(sc));
  test::MemorySink s;
  make_simulation(sc).run(s);
  std::vector<Envelope> e;
  for (int k = 1; k <= 8; ++k)
    e.push_back(test::averaged_envelope(s["axlebox" + std::to_string(k) + "_az"], sc.output.sample_rate, kBandLo, kBandHi));
  const Envelope& faulty = e[static_cast<std::size_t>(v.bearing - 1)];
  // The nearest companion line is 5.7% away (the roller's FTF sidebands): look within ±2%.
  const auto [at, amp] = faulty.peak(f.carrier, 0.02 * f.carrier);
  EXPECT_NEAR(at, f.carrier, 0.005 * f.carrier);
  // The frequencies are proportional to the speed (and to nothing else that varies here).
  const double paper = f.paper * v.speed_kmh / 350;
  EXPECT_NEAR(at, paper, 0.005 * paper);
  for (double line : {f.carrier, f.low, f.high})
    EXPECT_TRUE(faulty.stands_out(line)) << line << " Hz: " << faulty.prominence_db(line) << " dB";
  // The impacts ring the faulty bearing's own box: the line there is at least 12 dB above the same
  // line in every other box (26 dB or more over the other box on the same wheelset, which the impacts
  // reach through the axle; 140 dB over those of the other wheelsets).
  for (int k = 1; k <= 8; ++k) {
    if (k == v.bearing) continue;
    const double over = 20 * std::log10(faulty.level(f.carrier) / e[static_cast<std::size_t>(k - 1)].level(f.carrier));
    EXPECT_GE(over, 12.0) << "axle box " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, FaultVariantLines, ::testing::ValuesIn(kLineVariants), variant_name);

// The impacts against the closed form, at 100 kHz: each fault type on bearing 1 and on bearing 6, with
// a defect off the load-zone centre or a phase away from 0, a width other than 5 mm or another speed.
constexpr Variant kImpactVariants[] = {
    {.name = "OuterPosition30Phase40", .type = "outer", .position_deg = 30, .phase_deg = 40},
    {.name = "OuterBearing6PositionMinus45Speed300", .type = "outer", .bearing = 6, .speed_kmh = 300, .position_deg = -45},
    {.name = "InnerPhase90Width2mm", .type = "inner", .width_mm = 2, .phase_deg = 90},
    {.name = "InnerBearing6PhaseMinus60Width10mmSpeed200", .type = "inner", .bearing = 6, .width_mm = 10, .speed_kmh = 200,
     .phase_deg = -60},
    {.name = "RollerPhase120Width10mm", .type = "roller", .width_mm = 10, .phase_deg = 120},
    {.name = "RollerBearing6Width2mmSpeed300", .type = "roller", .bearing = 6, .width_mm = 2, .speed_kmh = 300},
};

class FaultVariantImpacts : public ::testing::TestWithParam<Variant> {};

TEST_P(FaultVariantImpacts, AtTheClosedFormTimesWithTheirAngleSizeAndDuration) {
  const Variant& v = GetParam();
  const double rate = 100000;
  const Scenario sc = variant_scenario(v, {"duration_s=0.25", "output.sample_rate_hz=" + std::to_string(rate),
                                           impulse_channels(v.bearing)});
  const test::Impacts m = test::impacts(sc);
  test::MemorySink s;
  const std::vector<Impulse> found = run_impulses(sc, s);
  const double h = 1 / rate, t_first = s.time.front(), t_last = s.time.back();
  // The sampled peak of a half-sine is within half a sample of its centre.
  const double sampled = 1 - std::cos(std::numbers::pi * h / (2 * m.duration));
  // The extremes of each quantity over the impulses, and at which impact.
  struct Range {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    long n_lo = 0, n_hi = 0;
    void operator()(double v, long n) {
      if (v < lo) lo = v, n_lo = n;
      if (v > hi) hi = v, n_hi = n;
    }
  } onset, duration, size, angle;
  std::vector<long> seen;
  for (const Impulse& p : found) {
    // Whole impulses only, and those standing clear of the 1 N detection (at the load zone's edge a
    // small half-sine crosses 1 N late).
    if (p.onset <= t_first || p.end >= t_last || p.peak < 1000.0) continue;
    const long n = std::lround((p.onset - m.first) / m.period);
    // The vertical model sees the impulse's radial share (docs/bearing-faults.md).
    const double tn = m.time(n), psi = m.angle(tn), FT = test::impulse_size(sc, psi) * test::radial_share(sc, n);
    seen.push_back(n);
    onset(p.onset - tn, n);
    duration(p.end - p.onset + h - m.duration, n);
    size((p.peak - FT) / FT, n);
    angle(std::remainder(p.angle - psi, 2 * std::numbers::pi), n);
  }
  // The impulse rises from 0 at t_n: its first sample above 1 N is the first sample after t_n.
  EXPECT_GT(onset.lo, 0.0) << "s from t_n, impact " << onset.n_lo;
  EXPECT_LE(onset.hi, h + 1e-9) << "s from t_n, impact " << onset.n_hi;
  // It lasts d/v: its samples are those within (t_n, t_n + Δt), one more or less.
  EXPECT_GE(duration.lo, -h - 1e-9) << "s off d/v, impact " << duration.n_lo;
  EXPECT_LE(duration.hi, h + 1e-9) << "s off d/v, impact " << duration.n_hi;
  // Its sampled peak is F_T(ψ), or at most the half-sine's drop half a sample from its centre.
  EXPECT_GE(size.lo, -sampled - 1e-6) << "of F_T, impact " << size.n_lo;
  EXPECT_LE(size.hi, 1e-6) << "of F_T, impact " << size.n_hi;
  // It pushes the box along e(ψ).
  EXPECT_GE(angle.lo, -1e-6) << "rad, impact " << angle.n_lo;
  EXPECT_LE(angle.hi, 1e-6) << "rad, impact " << angle.n_hi;
  // Every impact of the record that the load zone sizes well above the detection is there.
  long expected = 0, missing = 0, first_missing = 0;
  for (long n = std::lround(std::ceil((t_first - m.first) / m.period)); m.time(n) + m.duration < t_last; ++n) {
    if (m.time(n) <= t_first || test::impulse_size(sc, m.angle(m.time(n))) < 2000.0) continue;
    ++expected;
    if (std::find(seen.begin(), seen.end(), n) == seen.end() && missing++ == 0) first_missing = n;
  }
  EXPECT_GT(expected, 10);
  EXPECT_EQ(missing, 0) << "of " << expected << " impacts, the first at " << m.time(first_missing) << " s";
}

INSTANTIATE_TEST_SUITE_P(Variants, FaultVariantImpacts, ::testing::ValuesIn(kImpactVariants), variant_name);

}  // namespace
}  // namespace hstdyn

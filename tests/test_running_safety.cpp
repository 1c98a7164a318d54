// Running safety (analysis/running_safety.hpp) on closed forms and signals whose answer is known, and
// on the centred CRH-like car, which presses no flange.

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hstdyn/io/simulation_inputs.hpp"
#include "hstdyn/analysis/running_safety.hpp"
#include "hstdyn/forces/spatial_wheel_rail.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "test_support.hpp"

namespace hstdyn {
namespace {

using namespace analysis;

TEST(RunningSafety, NadalAndPrudhommeLimits) {
  // 70° and μ = 0.3: (tan 70° − 0.3)/(1 + 0.3 tan 70°) = (2.74748 − 0.3)/(1.824243) = 1.34163.
  EXPECT_NEAR(nadal_limit(70 * std::numbers::pi / 180, 0.3), 1.34163, 1e-5);
  EXPECT_NEAR(nadal_limit(std::numbers::pi / 4, 0), 1.0, 1e-12);
  // A 17 t axle (166.77 kN): 10 + 166.77/3 = 65.59 kN.
  EXPECT_NEAR(prudhomme_limit(17000 * 9.81), 10e3 + 17000 * 9.81 / 3, 1e-9);
  EXPECT_NEAR(prudhomme_limit(90e3, 0.85), 0.85 * 40e3, 1e-9);
}

TEST(RunningSafety, SlidingMeanMaximum) {
  std::vector<double> x(100, 1.0);
  for (std::size_t i = 40; i < 50; ++i) x[i] = 5.0;  // ten samples of 5
  const SlidingMax m = sliding_mean_max(x, 10);
  ASSERT_TRUE(m.found);
  EXPECT_DOUBLE_EQ(m.value, 5.0);
  EXPECT_EQ(m.at, 40u);
  EXPECT_NEAR(sliding_mean_max(x, 20).value, (10 * 5.0 + 10 * 1.0) / 20, 1e-12);
  // Samples left out do not count: the 5s alone, wherever the window lies over them.
  std::vector<bool> valid(100, false);
  for (std::size_t i = 40; i < 50; ++i) valid[i] = true;
  EXPECT_DOUBLE_EQ(sliding_mean_max(x, 30, valid).value, 5.0);
  EXPECT_FALSE(sliding_mean_max(x, 101).found);
}

// The ring of the streamed mean against every window's mean summed afresh: the same window found, the
// same mean to rounding, with samples left out and the window longer than the record.
TEST(RunningSafety, SlidingMeanStreamedMatchesEveryWindowSummed) {
  std::vector<double> x(500);
  std::vector<bool> valid(500);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::sin(0.37 * static_cast<double>(i)) + 0.002 * static_cast<double>(i);
    valid[i] = i % 7 != 3 && (i < 200 || i > 230);
  }
  for (const std::size_t window : {1u, 13u, 40u, 500u}) {
    SlidingMax brute;
    for (std::size_t start = 0; start + window <= x.size(); ++start) {
      double sum = 0;
      std::size_t n = 0;
      for (std::size_t j = start; j < start + window; ++j)
        if (valid[j]) sum += x[j], ++n;
      if (n > 0 && (!brute.found || sum / static_cast<double>(n) > brute.value))
        brute = {sum / static_cast<double>(n), start, true};
    }
    SlidingMeanMax streamed(window), negated(window);
    for (std::size_t i = 0; i < x.size(); ++i) streamed.add(x[i], valid[i]), negated.add(-x[i], valid[i]);
    ASSERT_TRUE(streamed.result().found) << window;
    EXPECT_EQ(streamed.result().at, brute.at) << window;
    EXPECT_NEAR(streamed.result().value, brute.value, 1e-12) << window;
    // The lowest mean: the largest of −x's, negated, to the bit and at the same window.
    ASSERT_TRUE(streamed.lowest().found) << window;
    EXPECT_EQ(streamed.lowest().value, -negated.result().value) << window;
    EXPECT_EQ(streamed.lowest().at, negated.result().at) << window;
    if (window < x.size()) {
      EXPECT_LT(streamed.lowest().value, streamed.result().value) << window;  // windows apart
    }
  }
  SlidingMeanMax longer(501);
  for (double v : x) longer.add(v);
  EXPECT_FALSE(longer.result().found);
}

// Y/Q of 0.4 with a 2 m stretch at 0.9, and a lift of the wheel (Q = 0: out of the mean, unloading 1).
TEST(RunningSafety, WheelQuotientAndUnloading) {
  const double fs = 1000, V = 100;  // 2 m is 20 samples
  std::vector<double> Y(2000), Q(2000, 50e3);
  for (std::size_t i = 0; i < Y.size(); ++i) Y[i] = 0.4 * Q[i];
  for (std::size_t i = 500; i < 520; ++i) Y[i] = 0.9 * Q[i];
  for (std::size_t i = 1000; i < 1005; ++i) Q[i] = Y[i] = 0;
  const WheelSafety w = wheel_safety(Y, Q, 60e3, fs, V);
  EXPECT_NEAR(w.max_yq_2m, 0.9, 1e-12);
  EXPECT_NEAR(w.yq_at, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(w.max_unloading, 1.0);
  EXPECT_NEAR(w.unloading_at, 1.0, 1e-12);
}

// Both wheels pushing their rails to the left: ΣY = Y_left − Y_right; either direction counts.
TEST(RunningSafety, TrackShiftForce) {
  const double fs = 1000, V = 100;
  std::vector<double> left(1000, 12e3), right(1000, -8e3);  // the right wheel pushes its rail inward: to the left
  EXPECT_NEAR(wheelset_safety(left, right, fs, V).max_track_shift_2m, 20e3, 1e-9);
  std::vector<double> l2(1000, -3e3), r2(1000, 4e3);  // both to the right
  EXPECT_NEAR(wheelset_safety(l2, r2, fs, V).max_track_shift_2m, 7e3, 1e-9);
}

// On straight smooth track the centred CRH-like car presses no flange and shifts no track.
TEST(RunningSafety, CentredCarIsSafe) {
  const Scenario sc = load_scenario(test::source_path("data/scenarios/crh380a_full3d.yaml"),
                                    {"track.enabled=false", "track.runin_m=0", "fault.type=none", "bearing.model=linear",
                                     "duration_s=1", "output.channels=[carbody_ay]", "output.sample_rate_hz=2000"});
  test::MemorySink sink;
  const Simulation sim = make_simulation(sc);
  const RunResult r = sim.run(sink);
  ASSERT_NE(r.section("running_safety"), nullptr);
  const SummaryValue& rs = *r.section("running_safety");
  const SummaryValue &wheels = rs.at("wheels"), &sets = rs.at("wheelsets");
  ASSERT_EQ(wheels.size(), 8u);
  ASSERT_EQ(sets.size(), 4u);
  const double flange = rs.at("flange_angle_deg").number() * std::numbers::pi / 180;
  EXPECT_NEAR(rs.at("nadal_limit").number(), nadal_limit(flange, 0.3), 1e-12);
  EXPECT_GT(flange, 60 * std::numbers::pi / 180);  // S1002's flange: about 70°
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    const SummaryValue& w = wheels.at(i);
    EXPECT_LT(std::abs(w.at("max_yq_2m").number()), 0.05) << w.at("wheel").string();
    EXPECT_LT(w.at("max_unloading").number(), 1e-3) << w.at("wheel").string();
    // At rest on its static loads: Q's percentile is the static load; no arc, no quasi-static forces.
    const double q0 = sim.statics().wheel_load[i];
    EXPECT_NEAR(w.at("q_20hz_p99_85_N").number(), q0, 1e-3 * q0) << w.at("wheel").string();
    EXPECT_TRUE(w.at("y_qst_N").is_null());
    EXPECT_EQ(w.at("qst_values").integer(), 0);
  }
  for (std::size_t i = 0; i < sets.size(); ++i) EXPECT_LT(sets.at(i).at("unloading_rate_20hz_max").number(), 2e-3);
  const SummaryValue& body = rs.at("carbody_accelerations");
  ASSERT_EQ(body.size(), 4u);  // y and z above each of the two bogies
  for (std::size_t i = 0; i < body.size(); ++i) EXPECT_LT(body.at(i).at("rms_m_s2").number(), 1e-3);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const SummaryValue& w = sets.at(i);
    EXPECT_LT(w.at("max_track_shift_force_2m_N").number(), 0.01 * w.at("prudhomme_limit_N").number())
        << w.at("wheelset").string();
  }
  EXPECT_EQ(rs.at("samples_outside_contact_tables").integer(), 0);
}

// Steady curving without cant: the quasi-static forces balance the car's weight and its centripetal
// force, Σ Q_qst = M g and Σ (Y_qst,left − Y_qst,right) = −M V²/R (the rails push the car toward the
// curve's centre at +y; Y is the wheels' force on the rails).
TEST(RunningSafety, QuasiStaticForcesBalanceTheCurve) {
  const Scenario sc = load_scenario(test::source_path("data/scenarios/crh380a_full3d.yaml"),
                                    {"track.enabled=false", "track.runin_m=0", "fault.type=none", "bearing.model=linear",
                                     "curve.radius_m=7000", "curve.cant_mm=0", "duration_s=1",
                                     "output.channels=[carbody_ay]", "output.sample_rate_hz=2000"});
  test::MemorySink sink;
  const Simulation sim = make_simulation(sc);
  const RunResult r = sim.run(sink);
  const SummaryValue& rs = *r.section("running_safety");
  const SummaryValue& wheels = rs.at("wheels");
  double mass = 0;
  for (const Body& b : sim.model().bodies) mass += b.mass;
  double q = 0, y = 0;
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    const SummaryValue& w = wheels.at(i);
    // Every 0.5 m: 10 of the 2000 samples at 97.2 m/s and 2 kHz, from the first.
    EXPECT_EQ(w.at("qst_values").integer(), 200);
    q += w.at("q_qst_N").number();
    const auto* wheel = dynamic_cast<const SpatialWheelRail*>(sim.model().wheels[i]);
    ASSERT_NE(wheel, nullptr);
    const bool left = wheel->side() == contact::Side::left;
    y += (left ? 1 : -1) * w.at("y_qst_N").number();
  }
  const double g = sim.model().gravity, V = 350 / 3.6;
  EXPECT_NEAR(q, mass * g, 0.01 * mass * g);
  EXPECT_NEAR(y, -mass * V * V / 7000, 0.02 * mass * V * V / 7000);
}

// Tables too narrow in roll for an irregular track: the samples beyond them are counted.
TEST(RunningSafety, CountsContactsBeyondTheTables) {
  const Scenario sc = load_scenario(test::source_path("data/scenarios/crh380a_full3d.yaml"),
                                    {"fault.type=none", "bearing.model=linear", "duration_s=0.5", "track.runin_m=20",
                                     "contact.roll_range_mrad=0.05", "contact.roll_step_mrad=0.05",
                                     "output.channels=[wheel1_outside_tables]", "output.sample_rate_hz=2000"});
  test::MemorySink sink;
  const RunResult r = make_simulation(sc).run(sink);
  long flagged = 0;
  for (double v : sink["wheel1_outside_tables"]) flagged += v > 0.5 ? 1 : 0;
  EXPECT_GT(flagged, 0);
  EXPECT_GE(r.section("running_safety")->at("samples_outside_contact_tables").integer(), flagged);
}

}  // namespace
}  // namespace hstdyn

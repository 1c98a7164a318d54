// Curves on the track: the layout's geometry against the clothoid's and the circle's closed forms, its
// frame rates against numerical derivatives, and a vehicle running through a transition into an arc
// against the steady curving state the static solve finds for the same arc (one method against
// another). The steady state's own checks (force balance, the wheelsets' shift) are in test_full3d.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hstdyn/io/simulation_inputs.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "hstdyn/track/layout.hpp"
#include "full3d_support.hpp"
#include "test_support.hpp"

namespace hstdyn {
namespace {

using track::Layout;

// A left-hand curve: 100 m of tangent from s = 0, a 200 m transition, a 300 m arc of R = 1000 m with
// 120 mm of cant, the exit transition, tangent.
constexpr double kEntry = 100, kTransition = 200, kArc = 300, kKappa = 1e-3;
const double kCant = -std::asin(0.12 / 1.5);
Layout test_curve() { return Layout::curve({kEntry, kTransition, kArc, kTransition, kKappa, kCant}); }

// In small angles the clothoid's heading is κ u²/(2L) and its offset κ u³/(6L) at u into it; the arc
// then adds κ u and κ u²/2 to the tangent the transition ends on.
TEST(TrackLayout, ClothoidAndArcClosedForms) {
  const Layout l = test_curve();
  EXPECT_TRUE(l.at(50).curvature == 0 && l.at(50).cant == 0 && l.at(50).heading == 0 && l.at(50).lateral == 0);
  for (double u : {0.0, 50.0, 137.0, 200.0}) {
    const auto p = l.at(kEntry + u);
    EXPECT_NEAR(p.curvature, kKappa * u / kTransition, 1e-15);
    EXPECT_NEAR(p.cant, kCant * u / kTransition, 1e-15);
    EXPECT_NEAR(p.heading, kKappa * u * u / (2 * kTransition), 1e-14);
    EXPECT_NEAR(p.lateral, kKappa * u * u * u / (6 * kTransition), 1e-12);
    if (u > 0 && u < kTransition) {
      EXPECT_NEAR(p.curvature_rate, kKappa / kTransition, 1e-18);
      EXPECT_NEAR(p.cant_rate, kCant / kTransition, 1e-18);
    }
  }
  const double psi1 = kKappa * kTransition / 2, y1 = kKappa * kTransition * kTransition / 6;
  for (double u : {10.0, 150.0, 299.0}) {
    const auto p = l.at(kEntry + kTransition + u);
    EXPECT_NEAR(p.curvature, kKappa, 1e-15);
    EXPECT_EQ(p.curvature_rate, 0);
    EXPECT_NEAR(p.cant, kCant, 1e-15);
    EXPECT_NEAR(p.heading, psi1 + kKappa * u, 1e-14);
    EXPECT_NEAR(p.lateral, y1 + psi1 * u + kKappa * u * u / 2, 1e-12);
  }
  // Past the exit: straight again, turned by the whole curve's κ (L + arc).
  const auto p = l.at(kEntry + 2 * kTransition + kArc + 50);
  EXPECT_EQ(p.curvature, 0);
  EXPECT_EQ(p.cant, 0);
  EXPECT_NEAR(p.heading, kKappa * (kTransition + kArc), 1e-14);
}

// On a circle a point ds ahead lies 2 sin²(κ ds/2)/κ off the tangent: the small-angle layout within
// (κ ds)²/12 of it, and a circle looks the same from every point of it.
TEST(TrackLayout, ConstantCurveIsACircleToSmallAngles) {
  const double kappa = 1 / 250.0;
  const Layout l = Layout::constant_curve(kappa, 0.05);
  for (double s0 : {-3000.0, 0.0, 12345.0})
    for (double ds : {-12.5, 2.0, 12.5}) {
      const auto r = l.relative(s0, s0 + ds, 80);
      const double exact = 2 * std::pow(std::sin(kappa * ds / 2), 2) / kappa;
      EXPECT_NEAR(r.lateral, exact, std::abs(exact) * std::pow(kappa * ds, 2) / 10);
      EXPECT_NEAR(r.heading, kappa * ds, 1e-12);
      EXPECT_EQ(r.cant, 0);
      EXPECT_NEAR(r.lateral_rate, 0, 1e-9);
      EXPECT_NEAR(r.heading_rate, 0, 1e-12);
    }
}

// The rates relative() gives are the time derivatives of the offsets it gives, for bodies at speed V
// (central differences, on each piece and across the knots' neighbourhoods).
TEST(TrackLayout, RelativeRatesAreTheOffsetsDerivatives) {
  const Layout l = test_curve();
  const double V = 80, h = 1e-4, x_b = -8.75;  // a body 8.75 m behind the reference
  for (double s : {40.0, 105.0, 190.0, 310.0, 450.0, 640.0, 790.0}) {
    const auto at = [&](double dt) { return l.relative(s + V * dt, s + V * dt + x_b, V); };
    const auto r = at(0), p = at(h), m = at(-h);
    EXPECT_NEAR(r.lateral_rate, (p.lateral - m.lateral) / (2 * h), 1e-6) << s;
    EXPECT_NEAR(r.heading_rate, (p.heading - m.heading) / (2 * h), 1e-8) << s;
    EXPECT_NEAR(r.cant_rate, (p.cant - m.cant) / (2 * h), 1e-8) << s;
  }
}

// Cant and its deficiency, EN 13803's way (over 1500 mm): 150 mm at 300 km/h on 7000 m leaves
// 1500 V²/(g R) − 150 = 1500 · 83.33²/(9.81 · 7000) − 150 = 1.6917 mm; the acceleration in the plane of
// the rails V²/R cos φ − g sin φ with sin φ = 0.1.
TEST(TrackLayout, CantDeficiency) {
  const double V = 300 / 3.6, R = 7000, g = 9.81;
  EXPECT_NEAR(track::cant_deficiency(V, R, 0.150, g) * 1e3, 1.6917, 1e-4);
  EXPECT_NEAR(track::uncompensated_acceleration(V, R, 0.150, g), V * V / R * std::sqrt(0.99) - g * 0.1, 1e-12);
  EXPECT_NEAR(track::cant_angle(0.150), std::asin(0.1), 1e-15);
}

// Through a transition into a long arc, the car settles on the steady curving state that the static
// solve finds for that arc alone: each body's lateral position and roll in its track frame. Conical
// wheels and Kalker's linear law give the arc one steady state (S1002's flat conicity near the centre
// leaves the wheelsets a range of them). The run starts on straight track (its own static state:
// centred), enters a 100 m transition 30 m ahead of the car body's centre and stays in the arc; the
// mean of the record's last second is compared.
TEST(Curves, TransitionRunSettlesOnTheSteadyCurvingState) {
  const std::vector<std::string> curve = {"speed_kmh=300",       "curve.radius_m=5000", "curve.cant_mm=120",
                                          "curve.direction=right", "contact.wheel_profile=conical",
                                          "contact.wheel_conicity=0.05", "contact.creep_law=linear"};
  std::vector<std::string> run = curve;
  for (const char* s : {"curve.entry_m=30", "curve.transition_m=100", "curve.arc_m=5000", "duration_s=10",
                        "output.channels=[carbody_y,carbody_roll,bogie1_y,bogie2_y,wheelset1_y,wheelset3_y]"})
    run.emplace_back(s);
  const Scenario moving = test::full3d(run), steady = test::full3d(curve);
  test::MemorySink sink;
  Simulation sim = make_simulation(moving);
  for (const Body& b : sim.model().bodies)
    for (int c : {kY, kRoll, kYaw})
      if (b.index[c] >= 0) {
        EXPECT_NEAR(sim.statics().q[b.index[c]], 0, 1e-9) << "starts centred: " << b.name << " " << c;
      }
  sim.run(sink);
  const Simulation still = make_simulation(steady);
  const Model& m = still.model();
  const auto coord = [&](const std::string& body, int c) {
    const int i = test::coord(m, body, c);
    EXPECT_GE(i, 0) << body;
    return i >= 0 ? still.statics().q[i] : 0.0;
  };
  const auto last_second = [&](const std::string& ch, double swing) {
    const auto& v = sink[ch];
    const std::size_t n = static_cast<std::size_t>(moving.output.sample_rate);
    double lo = v.back(), hi = v.back(), sum = 0;
    for (std::size_t i = v.size() - n; i < v.size(); ++i) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]), sum += v[i];
    EXPECT_LT(hi - lo, swing) << ch << " still moving";
    return sum / static_cast<double>(n);
  };
  struct Check {
    std::string channel, body;
    int c;
    double tol, swing;  // of the mean, and the swing left over the last second
  };
  // The car body's lateral and roll modes are the slowest to die out: a swing of under 1 mm and
  // 0.5 mrad is left of them after the transition's 1.2 s; the mean is the steady state's all the same.
  for (const Check& k : {Check{"carbody_y", "carbody", kY, 1e-4, 1e-3}, Check{"carbody_roll", "carbody", kRoll, 5e-5, 5e-4},
                         Check{"bogie1_y", "bogie1", kY, 5e-5, 2e-4}, Check{"bogie2_y", "bogie2", kY, 5e-5, 2e-4},
                         Check{"wheelset1_y", "wheelset1", kY, 5e-5, 2e-4},
                         Check{"wheelset3_y", "wheelset3", kY, 5e-5, 2e-4}}) {
    const double got = last_second(k.channel, k.swing), want = coord(k.body, k.c);
    std::printf("%-13s in the arc %+.5f, steady %+.5f\n", k.channel.c_str(), got * 1e3, want * 1e3);
    EXPECT_NEAR(got, want, k.tol) << k.channel;
  }
  EXPECT_GT(std::abs(coord("carbody", kY)), 1e-3) << "the check needs a state off the centre";
}

}  // namespace
}  // namespace hstdyn

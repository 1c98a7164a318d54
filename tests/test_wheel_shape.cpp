// Out-of-round wheels (contact/wheel_shape.hpp, docs/wheels.md): the radius deviation against the
// geometry it stands for, and the vehicle's response against a closed-form wheel–rail model.

#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "full3d_support.hpp"
#include "hstdyn/analysis/spectral.hpp"
#include "hstdyn/contact/wheel_shape.hpp"
#include "hstdyn/forces/hertz_constant.hpp"
#include "hstdyn/forces/spatial_wheel_rail.hpp"
#include "hstdyn/io/simulation_inputs.hpp"
#include "hstdyn/io/sweep.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "test_support.hpp"

namespace hstdyn {
namespace {

constexpr double kPi = std::numbers::pi;

WheelDefectSettings flat(double length, FlatShape shape, double centre = 0, double depth = 0) {
  WheelDefectSettings d;
  d.kind = WheelDefectKind::flat, d.length = length, d.shape = shape, d.phase = centre, d.depth = depth;
  return d;
}

WheelDefectSettings polygon(int order, double amplitude, double phase) {
  WheelDefectSettings d;
  d.kind = WheelDefectKind::polygon, d.order = order, d.amplitude = amplitude, d.phase = phase;
  return d;
}

TEST(WheelShape, AFreshFlatTouchesAtTheLowestPointOfTheCutWheel) {
  // The wheel with a chord cut from it, turned by Δ: its lowest point found over the shape's own
  // points (the arc outside the flat and the chord, 200 000 each) lies R + w(Δ) below the axle.
  const double R = 0.46, L = 0.06;
  const contact::WheelShape shape({flat(L, FlatShape::fresh)}, R);
  const double a0 = std::asin(L / (2 * R));
  for (double turn : {-0.07, -0.05, -0.03, -0.01, 0.0, 0.004, 0.02, 0.05, 0.1}) {
    double lowest = 0;  // the largest depth below the axle of any of the shape's points
    // Material angles measured from the flat's centre; turned by Δ the point at α lies at α + Δ from
    // the bottom, at depth r cos(α + Δ).
    constexpr int n = 200000;  // the arc's sampling leaves R (Δα)²/8 < 1e-10 m
    for (int i = 0; i <= n; ++i) {
      const double alpha = a0 + (2 * kPi - 2 * a0) * i / n;  // the arc
      lowest = std::max(lowest, R * std::cos(alpha + turn));
      const double u = -1 + 2.0 * i / n;  // the chord, from one end to the other
      const double x = u * R * std::sin(a0), y = R * std::cos(a0);  // in the flat's frame (y down)
      lowest = std::max(lowest, y * std::cos(turn) - x * std::sin(turn));
    }
    // The shape turns by +Δ; the deviation is against the rotation angle θ, the flat's centre touching
    // at θ = 0, so a turn of Δ is θ = −Δ.
    EXPECT_NEAR(shape.at(-turn).w, lowest - R, 2e-10) << "turn " << turn;
  }
  EXPECT_NEAR(-shape.at(0).w, R - std::sqrt(R * R - L * L / 4), 1e-15);
  // Its small-flat form L²/8R, short by less than (L/2R)²/2 of itself.
  EXPECT_NEAR(-shape.at(0).w, L * L / (8 * R), 0.5 * std::pow(L / (2 * R), 2) * L * L / (8 * R));
  EXPECT_EQ(shape.at(0.5).w, 0.0);  // away from the flat the wheel is round
}

TEST(WheelShape, ARoundedFlatIsARaisedCosineOfItsLengthAndDepth) {
  const double R = 0.46, L = 0.1, d = 0.4e-3;
  const contact::WheelShape shape({flat(L, FlatShape::rounded, 1.0, d)}, R);
  EXPECT_NEAR(shape.at(1.0).w, -d, 1e-15);
  EXPECT_NEAR(shape.at(1.0 + L / (2 * R) - 1e-9).w, 0.0, 1e-12);  // it meets the round wheel
  EXPECT_EQ(shape.at(1.0 + L / (2 * R) + 1e-9).w, 0.0);
  // Its mean over the revolution: ∫ −(d/2)(1 + cos 2πx/L) dx = −d L/2, over 2πR.
  double mean = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) mean += shape.at(2 * kPi * (i + 0.5) / n).w / n;
  EXPECT_NEAR(mean, -d * L / 2 / (2 * kPi * R), 1e-6 * d);
}

TEST(WheelShape, AnEccentricWheelIsItsFirstHarmonic) {
  // A circle whose centre lies e from the axle: its point below the axle at rotation θ is
  // e cos(θ − φ) + √(R² − e² sin²(θ − φ)) away; the first harmonic differs by at most e²/2R.
  const double R = 0.46, e = 0.3e-3, phi = 0.7;
  WheelDefectSettings d;
  d.kind = WheelDefectKind::eccentricity, d.amplitude = e, d.phase = phi;
  const contact::WheelShape shape({d}, R);
  for (double theta = 0; theta < 2 * kPi; theta += 0.1) {
    const double exact = e * std::cos(theta - phi) + std::sqrt(R * R - e * e * std::pow(std::sin(theta - phi), 2)) - R;
    EXPECT_NEAR(shape.at(theta).w, exact, e * e / (2 * R)) << theta;
  }
}

TEST(WheelShape, TheSlopeIsTheDeviationsDerivative) {
  // Central differences of w on a wheel with two polygons and both kinds of flat, away from the fresh
  // flat's kinks (its centre, its ends).
  const double R = 0.46;
  const contact::WheelShape shape({polygon(20, 20e-6, 0.3), polygon(3, 50e-6, -1.0), flat(0.05, FlatShape::fresh, 2.0),
                                   flat(0.08, FlatShape::rounded, 4.0, 0.3e-3)},
                                  R);
  const double h = 1e-7;
  int checked = 0;
  for (double theta = -7; theta < 7; theta += 0.0137) {
    const double derivative = (shape.at(theta + h).w - shape.at(theta - h).w) / (2 * h);
    EXPECT_NEAR(shape.at(theta).dw, derivative, 1e-7 * R) << theta;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  // Periodic in the revolution.
  EXPECT_NEAR(shape.at(2.01).w, shape.at(2.01 + 2 * kPi).w, 1e-15);
}

TEST(WheelShape, TheKeysOfOneKindAreRefusedOnAnother) {
  const auto load = [](const std::string& item) {
    return load_scenario_from_string("wheel_defects:\n  - " + item + "\n", test::source_path("data/scenarios/x.yaml"));
  };
  EXPECT_NO_THROW(load("{kind: polygon, wheel: 3, order: 20, amplitude_mm: 0.01}"));
  const auto refused = [&](const std::string& item, const std::string& key, const std::string& words) {
    try {
      load(item);
      ADD_FAILURE() << item << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_EQ(e.line(), 2) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("{kind: polygon, order: 0, amplitude_mm: 0.01}", "wheel_defects.1.order", "[1, 100000]");
  refused("{kind: polygon, order: 600, amplitude_mm: 0.01}", "wheel_defects.1.order", "Nyquist");
  refused("{kind: polygon, order: 20, amplitude_mm: 0.01, depth_mm: 1}", "wheel_defects.1.depth_mm", "takes");
  refused("{kind: flat, length_mm: 50, depth_mm: 1}", "wheel_defects.1.depth_mm", "follows from its chord");
  refused("{kind: flat, shape: rounded, length_mm: 50}", "wheel_defects.1.depth_mm", "missing");
  refused("{kind: flat, length_mm: 920}", "wheel_defects.1.length_mm", "diameter");
  refused("{kind: flat, shape: rounded, length_mm: 2900, depth_mm: 1}", "wheel_defects.1.length_mm", "circumference");
  refused("{kind: flat, length_mm: 0}", "wheel_defects.1.length_mm", "> 0");
  refused("{kind: polygon, order: 20, amplitude_mm: 0}", "wheel_defects.1.amplitude_mm", "(0, 5]");
  // A raised cosine deeper than the chord across its arc (2R sin²(L/4R) = 0.109 mm for 20 mm).
  refused("{kind: flat, shape: rounded, length_mm: 20, depth_mm: 0.11}", "wheel_defects.1.depth_mm", "bridge");
  EXPECT_NO_THROW(load("{kind: flat, shape: rounded, length_mm: 20, depth_mm: 0.108}"));
  refused("{kind: eccentricity, wheel: 9, amplitude_mm: 0.1}", "wheel_defects.1.wheel", "[1, 8]");
  refused("{wheel: 2, amplitude_mm: 0.1}", "wheel_defects.1.kind", "missing");
}

TEST(WheelShape, EveryKeyOfAnItemRoundTripsThroughTheDump) {
  // Every kind with every key it takes, in one car and in a train's second car.
  const std::string items =
      "  - {kind: polygon, wheel: 3, order: 20, amplitude_mm: 0.015, phase_deg: 30}\n"
      "  - {kind: eccentricity, wheel: 4, amplitude_mm: 0.2, phase_deg: -45}\n"
      "  - {kind: flat, wheel: 5, length_mm: 40, phase_deg: 10}\n"
      "  - {kind: flat, wheel: 8, length_mm: 70, shape: rounded, depth_mm: 0.25, phase_deg: 200}\n";
  const Scenario s = load_scenario_from_string("wheel_defects:\n" + items, test::source_path("data/scenarios/x.yaml"));
  ASSERT_EQ(s.wheel_defects.size(), 4u);
  const WheelDefectSettings& p = s.wheel_defects[0];
  EXPECT_EQ(p.kind, WheelDefectKind::polygon);
  EXPECT_EQ(p.wheel, 3);
  EXPECT_EQ(p.order, 20);
  EXPECT_DOUBLE_EQ(p.amplitude, 0.015e-3);
  EXPECT_DOUBLE_EQ(p.phase, 30 * kPi / 180);
  EXPECT_EQ(s.wheel_defects[1].kind, WheelDefectKind::eccentricity);
  EXPECT_DOUBLE_EQ(s.wheel_defects[2].length, 0.04);
  EXPECT_EQ(s.wheel_defects[2].shape, FlatShape::fresh);
  EXPECT_EQ(s.wheel_defects[3].shape, FlatShape::rounded);
  EXPECT_DOUBLE_EQ(s.wheel_defects[3].depth, 0.25e-3);
  const std::string dump = dump_scenario_yaml(s);
  const Scenario back = load_scenario_from_string(dump, test::temp_file("dump.yaml"));
  EXPECT_EQ(dump_scenario_yaml(back), dump);
  EXPECT_EQ(run_id(back), run_id(s));
  // Round wheels write no list: the scenario's id is that of a scenario that never heard of them.
  const Scenario round = load_scenario_from_string("speed_kmh: 300\n", test::source_path("data/scenarios/x.yaml"));
  EXPECT_EQ(dump_scenario_yaml(round).find("wheel_defects"), std::string::npos);
  EXPECT_NE(run_id(round), run_id(load_scenario_from_string("speed_kmh: 300\nwheel_defects:\n" + items,
                                                            test::source_path("data/scenarios/x.yaml"))));
}

TEST(WheelShape, EachCarOfATrainGivesItsOwnWheels) {
  const std::string crh = test::source_path("data/vehicles/crh380a_like.yaml");
  const std::string yaml = "cars:\n  - vehicle: {file: " + crh + "}\n  - vehicle: {file: " + crh +
                           "}\n    wheel_defects:\n      - {kind: flat, wheel: 2, length_mm: 30}\n";
  const Scenario s = load_scenario_from_string(yaml, test::source_path("data/scenarios/train.yaml"));
  EXPECT_TRUE(s.car(0).wheel_defects.empty());
  ASSERT_EQ(s.car(1).wheel_defects.size(), 1u);
  EXPECT_EQ(s.car(1).wheel_defects[0].wheel, 2);
  const std::string dump = dump_scenario_yaml(s);
  EXPECT_EQ(dump_scenario_yaml(load_scenario_from_string(dump, test::temp_file("train_dump.yaml"))), dump);
  // At the top level a train's wheels are refused: each car gives its own.
  EXPECT_THROW(load_scenario_from_string(yaml + "wheel_defects:\n  - {kind: flat, length_mm: 30}\n",
                                         test::source_path("data/scenarios/train.yaml")),
               InputError);
  // The flat is car 2's second wheel's, and no other wheel's.
  const Simulation sim = make_simulation(s);
  std::vector<std::string> shaped;
  for (const auto* w : sim.model().wheels)
    for (const ElementOutput& o : w->outputs())
      if (o.name.find("radius_deviation") != std::string::npos) shaped.push_back(o.name);
  EXPECT_EQ(shaped, std::vector<std::string>{"car2_wheel2_radius_deviation"});
}

// The harmonic response of one wheelset's vertical chain to a radius deviation A cos(ω t) on both
// wheels, with the bogie frame at rest (its motion at these frequencies is a few thousandths of the
// axle boxes'): the wheelset (m_w) on two Hertz springs linearised at the static wheel load P₀,
// k_H = (3/2) P₀^{1/3}/G, two axle boxes (m_a) on their bearings (k_b, c_b) and primary suspensions
// (k_p, c_p). Returns the amplitudes of the axle box's and the wheelset's accelerations and of the
// wheel's force.
struct Harmonic {
  double axlebox_acc, wheelset_acc, wheel_force;
};
Harmonic two_mass_response(const Scenario& sc, double omega, double A) {
  const VehicleParams& v = sc.vehicle;
  const double g = v.gravity;
  const double weight = (v.carbody.mass + 2 * v.bogie.mass + 4 * v.wheelset.mass + 8 * v.axlebox.mass) * g;
  const double P0 = weight / 8;
  const double kH = 1.5 * std::cbrt(P0) / v.contact.G;
  const std::complex<double> i(0, 1);
  const std::complex<double> kb = v.bearing.kb + i * omega * v.bearing.cb;
  const std::complex<double> kp = test::primary(v).kz + i * omega * test::primary(v).cz;
  const double w2 = omega * omega;
  // [−m_w ω² + 2 k_H + 2 k_b, −2 k_b; −k_b, −m_a ω² + k_b + k_p] (z_w, z_a) = (2 k_H A, 0)
  const std::complex<double> a11 = -v.wheelset.mass * w2 + 2 * kH + 2.0 * kb, a12 = -2.0 * kb, a21 = -kb,
                             a22 = -v.axlebox.mass * w2 + kb + kp;
  const std::complex<double> det = a11 * a22 - a12 * a21;
  const std::complex<double> zw = 2 * kH * A * a22 / det, za = -a21 * (2 * kH * A) / det;
  return {std::abs(za) * w2, std::abs(zw) * w2, std::abs(kH * (A - zw))};
}

// The amplitude of x's harmonic at ω over the samples from t_from on: least squares on cos, sin and
// a constant.
double harmonic_amplitude(const std::vector<double>& x, const std::vector<double>& time, double t_from, double omega) {
  double s[3][3] = {}, b[3] = {};
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double t = time[k];
    if (t < t_from) continue;
    const double f[3] = {std::cos(omega * t), std::sin(omega * t), 1};
    for (int i = 0; i < 3; ++i) {
      b[i] += f[i] * x[k];
      for (int j = 0; j < 3; ++j) s[i][j] += f[i] * f[j];
    }
  }
  Eigen::Matrix3d M;
  Eigen::Vector3d r;
  for (int i = 0; i < 3; ++i) {
    r[i] = b[i];
    for (int j = 0; j < 3; ++j) M(i, j) = s[i][j];
  }
  const Eigen::Vector3d c = M.ldlt().solve(r);
  return std::hypot(c[0], c[1]);
}

TEST(WheelShape, APolygonDrivesTheWheelsetAsTheClosedFormSays) {
  // Order 6 at 100 km/h (57.7 Hz), 1 µm on both wheels of wheelset 1, smooth rigid track.
  const Scenario sc = test::healthy_scenario(
      {"speed_kmh=100", "duration_s=1", "track.enabled=false", "track.runin_m=10", "output.sample_rate_hz=5000",
       "wheel_defects=[{kind: polygon, wheel: 1, order: 6, amplitude_mm: 0.001},"
       " {kind: polygon, wheel: 2, order: 6, amplitude_mm: 0.001}]"});
  test::MemorySink s;
  make_simulation(sc).run(s);
  const double omega = 6 * sc.speed / sc.vehicle.wheel_radius;
  const Harmonic want = two_mass_response(sc, omega, 1e-6);
  const double box = harmonic_amplitude(s["axlebox1_az"], s.time, 0.5, omega);
  const double wheelset = harmonic_amplitude(s["wheelset1_az"], s.time, 0.5, omega);
  const double force = harmonic_amplitude(s["wheel1_fn"], s.time, 0.5, omega);
  std::printf("axle box %.5f (closed form %.5f) m/s², wheelset %.5f (%.5f) m/s², wheel force %.2f (%.2f) N\n", box,
              want.axlebox_acc, wheelset, want.wheelset_acc, force, want.wheel_force);
  EXPECT_NEAR(box, want.axlebox_acc, 0.005 * want.axlebox_acc);
  EXPECT_NEAR(wheelset, want.wheelset_acc, 0.005 * want.wheelset_acc);
  EXPECT_NEAR(force, want.wheel_force, 0.005 * want.wheel_force);
  // The deviation the contact saw is the polygon's, after the run-in.
  EXPECT_NEAR(harmonic_amplitude(s["wheel1_radius_deviation"], s.time, 0.0, omega), 1e-6, 1e-9);
  // The other wheelsets' wheels are round.
  EXPECT_FALSE(s.has("wheel3_radius_deviation"));
}

TEST(WheelShape, AHighOrderPolygonShowsAtNVOverPiD) {
  // Order 20 at 300 km/h: its line n V/(π D), 576.7 Hz, is the axle box's largest above 100 Hz.
  const Scenario sc = test::healthy_scenario(
      {"speed_kmh=300", "duration_s=1", "track.enabled=false", "track.runin_m=10",
       "output.channels=[axlebox1_az]", "wheel_defects=[{kind: polygon, wheel: 1, order: 20, amplitude_mm: 0.002}]"});
  test::MemorySink s;
  make_simulation(sc).run(s);
  const double line = 20 * sc.speed / (kPi * 2 * sc.vehicle.wheel_radius);
  const auto psd = analysis::welch(s["axlebox1_az"], sc.output.sample_rate, 4096, 2048);
  const double df = psd.frequency[1] - psd.frequency[0];
  std::size_t peak = 0;
  for (std::size_t k = 0; k < psd.frequency.size(); ++k)
    if (psd.frequency[k] > 100 && (peak == 0 || psd.value[k] > psd.value[peak])) peak = k;
  EXPECT_NEAR(psd.frequency[peak], line, df) << "the line at " << line << " Hz, bins of " << df << " Hz";
}

TEST(WheelShape, Full3dSeesThePolygonAsTheVerticalModelDoes) {
  // The same polygon on the CRH-like car in full3d with the vertical model's normal law: the
  // closed form of the vertical chain holds there too (its lateral motion is not excited). Its wheel
  // turns at Ω = V/r_c, the centred wheelset's rolling radius, so the line is taken from the spin.
  const Scenario sc = test::full3d({"speed_kmh=100", "duration_s=0.6", "track.runin_m=10", "contact.normal_law=constant",
                              "output.sample_rate_hz=5000",
                              "wheel_defects=[{kind: polygon, wheel: 1, order: 6, amplitude_mm: 0.001},"
                              " {kind: polygon, wheel: 2, order: 6, amplitude_mm: 0.001}]"});
  test::MemorySink s;
  Simulation sim = make_simulation(sc);
  sim.run(s);
  const double spin = dynamic_cast<const SpatialWheelRail&>(*sim.model().wheels[0]).spin();
  const double omega = 6 * spin;
  const Harmonic want = two_mass_response(sc, omega, 1e-6);
  const double box = harmonic_amplitude(s["axlebox1_az"], s.time, 0.3, omega);
  const double force = harmonic_amplitude(s["wheel1_fn"], s.time, 0.3, omega);
  std::printf("full3d: axle box %.5f (closed form %.5f) m/s², wheel force %.2f (%.2f) N\n", box, want.axlebox_acc,
              force, want.wheel_force);
  EXPECT_NEAR(box, want.axlebox_acc, 0.01 * want.axlebox_acc);
  EXPECT_NEAR(force, want.wheel_force, 0.01 * want.wheel_force);
}

TEST(WheelShape, AFlatIsNotSteppedOverOnASmoothRail) {
  // A 40 mm flat at 300 km/h on a smooth rigid track passes in 0.5 ms, where nothing else makes the
  // integrator step short: its edges are breakpoints. The wheel force's peaks and dips against the
  // same run with every step at most 20 µs.
  const auto run = [](const std::string& max_step) {
    const Scenario sc = test::healthy_scenario(
        {"speed_kmh=300", "duration_s=0.3", "track.enabled=false", "track.runin_m=10", "output.channels=[wheel1_fn]",
         "wheel_defects=[{kind: flat, wheel: 1, length_mm: 40}]", "solver.max_step_s=" + max_step});
    test::MemorySink s;
    make_simulation(sc).run(s);
    const std::vector<double>& f = s["wheel1_fn"];
    return std::make_pair(*std::max_element(f.begin(), f.end()), *std::min_element(f.begin(), f.end()));
  };
  const auto [peak, dip] = run("0");
  const auto [peak_short, dip_short] = run("2e-5");
  std::printf("wheel force from %.0f to %.0f N (steps of at most 20 µs: %.0f to %.0f N)\n", dip, peak, dip_short,
              peak_short);
  EXPECT_NEAR(peak, peak_short, 0.02 * peak_short);
  EXPECT_EQ(dip, dip_short);  // the wheel leaves the rail in both
  EXPECT_GT(peak, 1.1 * static_wheel_load(test::healthy_scenario().vehicle));  // the impact is there
}

TEST(WheelShape, WithoutARunInTheWheelsAreOutOfRoundFromTheStart) {
  // runin_m 0: no fade; the record's first sample sees the polygon at θ = 0, A cos(−phase), on every
  // wheel, the trailing one included.
  const Scenario sc = test::healthy_scenario(
      {"duration_s=0.01", "track.enabled=false", "track.runin_m=0",
       "output.channels=[wheel1_radius_deviation, wheel8_radius_deviation]",
       "wheel_defects=[{kind: polygon, wheel: 1, order: 3, amplitude_mm: 0.01, phase_deg: 60},"
       " {kind: polygon, wheel: 8, order: 3, amplitude_mm: 0.01, phase_deg: 60}]"});
  test::MemorySink s;
  make_simulation(sc).run(s);
  ASSERT_EQ(s.time.front(), 0.0);
  EXPECT_NEAR(s["wheel1_radius_deviation"].front(), 1e-5 * std::cos(kPi / 3), 1e-15);
  EXPECT_NEAR(s["wheel8_radius_deviation"].front(), 1e-5 * std::cos(kPi / 3), 1e-15);
}

TEST(WheelShape, TheMomentAboutTheAxleIsTheEnergysGradientInTheSpin) {
  // On a fresh flat's flank, the contact's pitch moment equals −∂V/∂β.
  Simulation sim = make_simulation(test::full3d({"contact.creep_law=none", "contact.normal_law=constant",
                                           "wheel_defects=[{kind: flat, wheel: 1, length_mm: 60, phase_deg: 0}]"}));
  const Model& m = sim.model();
  Data d = make_data(m);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nq);
  set_state(m, d, sim.statics().q.data(), v.data());
  set_frames(m, 0, d);
  const auto* e = m.wheels[0];
  const int ws = dynamic_cast<const SpatialWheelRail&>(*e).wheelset();
  const int offset = m.bodies[static_cast<std::size_t>(ws)].offset;
  d.q[offset + kPitch] = 0.02;  // the flat's flank at the contact at t = 0
  d.f.setZero();
  e->add_forces(m, 0, d);
  const Vec6 f = rigid_coords(d.f, offset);
  const double h = 1e-7, q0 = d.q[offset + kPitch];
  d.q[offset + kPitch] = q0 + h;
  const double up = e->potential_energy(m, 0, d);
  d.q[offset + kPitch] = q0 - h;
  const double down = e->potential_energy(m, 0, d);
  const double gradient = -(up - down) / (2 * h);
  std::printf("pitch moment %.6e N·m, −∂V/∂β %.6e N·m\n", f[kPitch], gradient);
  EXPECT_GT(std::abs(f[kPitch]), 100.0);
  EXPECT_NEAR(f[kPitch], gradient, 1e-4 * std::abs(f[kPitch]));
}

}  // namespace
}  // namespace hstdyn

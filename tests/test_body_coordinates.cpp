// Bodies declare their coordinates; Data holds one flat state by offsets. A modal body (a simply
// supported Euler–Bernoulli beam of span L, bending stiffness EI, mass per length ρA, its modes
// φ_k(x) = sin(kπx/L) along z: M_k = ρA L/2, K_k = EI (kπ/L)⁴ L/2, P_k = ρA L (1 − cos kπ)/(kπ))
// carries a rigid mass m on a spring k_s at mid-span, against closed forms:
//  - its static mid-span deflection under its own weight and the mass's,
//      w = 5 ρA g L⁴/(384 EI) + m g L³/(48 EI),
//    and the mass sits m g/k_s lower (31 modes: the series' tail is below 1e-5 of w);
//  - with one mode, the two natural frequencies of det(K − ω² M) = 0 for
//      M = diag(M_1, m),  K = [[K_1 + k_s, −k_s], [−k_s, k_s]]   (φ_1(L/2) = 1);
//  - undamped, T + V stays constant while it vibrates, and locking the even modes (zero in a
//    symmetric load) changes nothing;
//  - with a damped spring, the power of the forces on the coordinates, q̇ · Q, is the spring's power
//    F · (Φ η̇ − ż) (its point's velocity and the modes' force Φᵀ F agree) plus the weight's and the
//    beam's strain forces' power, −g P · η̇ − K η · η̇ − m g ż.
// And the presets' rigid bodies lie in the flat state six by six, in the layout's order.

#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "hstdyn/forces/axial_spring_damper.hpp"
#include "hstdyn/model/data.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/sim/modal.hpp"
#include "hstdyn/sim/statics.hpp"
#include "full3d_support.hpp"
#include "hstdyn/io/simulation_inputs.hpp"
#include "rig_support.hpp"

namespace hstdyn {
namespace {

constexpr double kPi = std::numbers::pi;
// A rail-like beam (UIC 60: EI = 210 GPa · 30.55e-6 m⁴, 60.2 kg/m) over a made-up 12 m span.
constexpr double kL = 12, kEI = 210e9 * 30.55e-6, kRhoA = 60.2, kG = 9.81;
constexpr double kMass = 800, kSpring = 2e7;  // kg, N/m

class Beam final : public BodyModes {
 public:
  explicit Beam(int modes) : n_(modes) {}
  int size() const override { return n_; }
  double mass(int) const override { return kRhoA * kL / 2; }
  double stiffness(int k) const override { return kEI * std::pow((k + 1) * kPi / kL, 4) * kL / 2; }
  double damping(int) const override { return 0; }
  double weight_participation(int k) const override {
    return kRhoA * kL * (1 - std::cos((k + 1) * kPi)) / ((k + 1) * kPi);
  }
  Eigen::Matrix3Xd shape_at(const Vec3& rho) const override {
    Eigen::Matrix3Xd s = Eigen::Matrix3Xd::Zero(3, n_);
    for (int k = 0; k < n_; ++k) s(2, k) = std::sin((k + 1) * kPi * rho.x() / kL);
    return s;
  }

 private:
  int n_;
};

// The beam (its left support at the origin), the mass above mid-span free along z, the spring
// between them. `locked_even`: the beam's even modes held at zero.
std::shared_ptr<Model> beam_and_mass(int modes, bool locked_even = false, double damping = 0) {
  Body beam{"rail", BodyKind::carbody, 0, kRhoA * kL, Vec3::Ones(), Vec3::Zero()};
  beam.modes = std::make_shared<Beam>(modes);
  if (locked_even)
    for (int k = 0; k < modes; ++k) beam.active.push_back(k % 2 == 0);
  const Vec3 mid(kL / 2, 0, 0);
  Body mass{"mass", BodyKind::bogie, 1, kMass, Vec3::Ones(), mid + Vec3(0, 0, 0.5), test::moving({kZ})};
  auto m = test::rig({beam, mass}, kG);
  test::add_element(*m, std::make_unique<AxialSpringDamper>("spring", attach(*m, 0, mid), attach(*m, 1, mid), kSpring,
                                                            damping, Vec3(0, 0, 1)));
  return m;
}

double midspan(const Model& m, const Eigen::VectorXd& q) {
  Data d = make_data(m);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nq);
  set_state(m, d, q.data(), v.data());
  return attach(m, 0, Vec3(kL / 2, 0, 0)).shape.row(2).dot(d.q.segment(m.bodies[0].offset, m.bodies[0].size()));
}

TEST(BodyCoordinates, ModalBodiesAndRigidOnesShareOneFlatState) {
  const auto m = beam_and_mass(5, true);
  EXPECT_EQ(m->nc, 5 + 6);
  EXPECT_EQ(m->nq, 3 + 1);  // modes 1, 3, 5 and the mass's z
  EXPECT_EQ(m->bodies[1].offset, 5);
  EXPECT_EQ(m->coord_name(1), "rail_mode3");
  EXPECT_EQ(m->coord_name(3), "mass_z");
  EXPECT_EQ(m->active_offset[3], 5 + kZ);
  EXPECT_DOUBLE_EQ(m->mass_diag[0], kRhoA * kL / 2);
  EXPECT_DOUBLE_EQ(m->mass_diag[3], kMass);
}

TEST(BodyCoordinates, TheBeamSagsUnderItsWeightAndTheMassAsTheClosedForm) {
  const auto m = beam_and_mass(31);
  const StaticEquilibrium s = solve_static(*m, 0);
  const double w = 5 * kRhoA * kG * std::pow(kL, 4) / (384 * kEI) + kMass * kG * std::pow(kL, 3) / (48 * kEI);
  EXPECT_NEAR(midspan(*m, s.q), -w, 1e-5 * w);
  const int z = m->bodies[1].index[kZ];
  EXPECT_NEAR(s.q[z], -w - kMass * kG / kSpring, 1e-5 * w);
  // Held at zero, the even modes (which a symmetric load does not excite) change nothing.
  const auto odd = beam_and_mass(31, true);
  const StaticEquilibrium so = solve_static(*odd, 0);
  EXPECT_NEAR(midspan(*odd, so.q), midspan(*m, s.q), 1e-9 * w);
}

TEST(BodyCoordinates, OneModeAndTheMassVibrateAtTheTwoByTwoClosedForm) {
  const auto m = beam_and_mass(1);
  const StaticEquilibrium s = solve_static(*m, 0);
  const std::vector<Mode> modes = natural_modes(*m, 0, s.q);
  ASSERT_EQ(modes.size(), 2u);
  const double M1 = kRhoA * kL / 2, K1 = kEI * std::pow(kPi / kL, 4) * kL / 2;
  // det [[K1 + k − ω² M1, −k], [−k, k − ω² m]] = 0: a quadratic in ω².
  const double a = M1 * kMass, b = -((K1 + kSpring) * kMass + kSpring * M1), c = K1 * kSpring;
  const double disc = std::sqrt(b * b - 4 * a * c);
  const double f_low = std::sqrt((-b - disc) / (2 * a)) / (2 * kPi), f_high = std::sqrt((-b + disc) / (2 * a)) / (2 * kPi);
  EXPECT_NEAR(modes[0].frequency, f_low, 1e-6 * f_low);
  EXPECT_NEAR(modes[1].frequency, f_high, 1e-6 * f_high);
  EXPECT_EQ(modes[1].name, "rail mode1");
}

TEST(BodyCoordinates, UndampedItKeepsItsEnergyWhileItVibrates) {
  const auto m = beam_and_mass(7);
  Data d = make_data(*m);
  const int n = m->nq;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m->state_size());
  y[0] = 2e-3;                       // mode 1
  y[2] = -1e-3;                      // mode 3
  y[n + m->bodies[1].index[kZ]] = 0.05;  // the mass moving, m/s
  const auto energy = [&](const Eigen::VectorXd& yy) {
    set_state(*m, d, yy.data(), yy.data() + n);
    return kinetic_energy(*m, 0, d) + potential_energy(*m, 0, d);
  };
  const double E0 = energy(y);
  // Classical Runge–Kutta at a 400th of the fastest mode's period, over a slow one's.
  const double fastest = std::sqrt(m->bodies[0].modes->stiffness(6) / m->bodies[0].modes->mass(6));
  const double h = 2 * kPi / fastest / 400, t_end = 2 * kPi / std::sqrt(kSpring / kMass);
  double worst = 0, moved = 0;
  test::integrate(*m, d, y, h, t_end, [&](double, const Eigen::VectorXd& yy) {
    worst = std::max(worst, std::abs(energy(yy) - E0));
    moved = std::max(moved, std::abs(yy[0] - 2e-3));
  });
  EXPECT_LT(worst, 1e-7 * std::abs(E0));
  EXPECT_GT(moved, 1e-4);  // it did vibrate
}

TEST(BodyCoordinates, TheForcesPowerOnTheCoordinatesIsTheElementsPower) {
  const auto m = beam_and_mass(5, false, 3e4);
  const BodyModes& beam = *m->bodies[0].modes;
  Data d = make_data(*m);
  const int n = m->nq;
  Eigen::VectorXd q(n), v(n);
  q << 1e-3, -2e-4, 3e-4, 1e-4, -5e-5, -2e-3;
  v << 0.02, 0.01, -0.03, 0.004, 0.05, -0.07;
  set_state(*m, d, q.data(), v.data());
  compute_forces(*m, 0, d);
  double expected = m->elements[0]->power(*m, 0, d) - kMass * kG * v[5];
  for (int k = 0; k < 5; ++k) expected -= (kG * beam.weight_participation(k) + beam.stiffness(k) * q[k]) * v[k];
  EXPECT_NEAR(v.dot(d.gen_force), expected, 1e-12 * kMass * kG);
  EXPECT_LT(m->elements[0]->power(*m, 0, d), 0);  // the damper takes energy out
}

TEST(BodyCoordinates, ThePresetsRigidBodiesLieSixBySixInLayoutOrder) {
  for (const bool full : {false, true}) {
    const char* preset = full ? "full3d" : "vertical2d";
    const Simulation sim =
        make_simulation(full ? test::full3d({"duration_s=0.01"}) : test::default_scenario({"duration_s=0.01"}));
    const Model& m = sim.model();
    ASSERT_EQ(m.bodies.size(), 15u) << preset;
    EXPECT_EQ(m.nc, 6 * 15) << preset;
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
      EXPECT_TRUE(m.bodies[b].rigid());
      EXPECT_EQ(m.bodies[b].offset, 6 * static_cast<int>(b)) << preset << " " << m.bodies[b].name;
    }
  }
}

}  // namespace
}  // namespace hstdyn

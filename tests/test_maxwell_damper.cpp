// The Maxwell element (a spring in series with a damper, with the damper's elongation as an internal
// state) against its closed form, in a model built by hand: a mass on the element, its other end on a
// body that does not move. With m v + c z conserved (zero at the start), z = −(m/c) ẋ, so the mass
// obeys m ẍ + (m k/c) ẋ + k x = 0: a damped oscillator with ω0² = k/m, 2ζω0 = k/c.

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "hstdyn/forces/maxwell_damper.hpp"
#include "hstdyn/model/data.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/track/track.hpp"
#include "rig_support.hpp"

namespace hstdyn {
namespace {

constexpr double kMass = 100, kK = 1e5, kZeta = 0.2;
const double kW0 = std::sqrt(kK / kMass);
const double kC = kK / (2 * kZeta * kW0);

std::shared_ptr<Model> mass_on_maxwell() {
  Body ground{"ground", BodyKind::carbody, 0, 1.0, Vec3::Ones(), Vec3::Zero(), test::moving({})};
  Body mass{"mass", BodyKind::axlebox, 1, kMass, Vec3::Ones(), Vec3(1, 0, 0), test::moving({kX})};
  auto m = test::rig({ground, mass});
  test::add_element(*m, std::make_unique<MaxwellDamper>("damper", attach(*m, 0, Vec3(1, 0, 0)), attach(*m, 1, Vec3(1, 0, 0)),
                                                        kK, kC, Vec3(1, 0, 0)));
  return m;
}

double closed_form(double x0, double t) {
  const double wd = kW0 * std::sqrt(1 - kZeta * kZeta);
  return x0 * std::exp(-kZeta * kW0 * t) * (std::cos(wd * t) + kZeta * kW0 / wd * std::sin(wd * t));
}

TEST(MaxwellDamper, MassOnItRingsDownAsTheClosedForm) {
  const auto m = mass_on_maxwell();
  ASSERT_EQ(m->state_size(), 3);
  Data d = make_data(*m);
  // Classical Runge–Kutta at a step a thousandth of the period: its error ~ (ω h)⁴ is far below 1e-6.
  const double h = 2e-4 / kW0 * 2 * std::acos(-1.0), x0 = 0.01;
  Eigen::VectorXd y(3), k1(3), k2(3), k3(3), k4(3);
  y << x0, 0.0, 0.0;
  double t = 0, worst = 0, energy_rate_err = 0;
  const auto f = [&](double tt, const Eigen::VectorXd& yy, Eigen::VectorXd& out) { rhs(*m, tt, yy.data(), out.data(), d); };
  while (t < 3 / (kZeta * kW0)) {
    f(t, y, k1);
    f(t + h / 2, y + h / 2 * k1, k2);
    f(t + h / 2, y + h / 2 * k2, k3);
    f(t + h, y + h * k3, k4);
    // The stored and kinetic energies fall at the rate the damper dissipates, F²/c, which is also
    // minus the element's power on the mass less the rate of its stored energy.
    f(t, y, k1);
    const double F = d.outputs[0];
    const double power = m->elements[0]->power(*m, t, d);
    const double dV = F * (y[1] - k1[2]);  // dV/dt = k(Δ − z)(Δ̇ − ż)
    energy_rate_err = std::max(energy_rate_err, std::abs(power + dV + F * F / kC) / (kK * x0 * x0 * kW0));
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += h;
    worst = std::max(worst, std::abs(y[0] - closed_form(x0, t)));
  }
  EXPECT_LT(worst, 1e-6 * x0);
  EXPECT_LT(energy_rate_err, 1e-12);
  // m v + c z is conserved.
  EXPECT_NEAR(kMass * y[1] + kC * y[2], 0.0, 1e-9 * kC * x0);
}

TEST(MaxwellDamper, AtRestItCarriesNoLoad) {
  const auto m = mass_on_maxwell();
  Data d = make_data(*m);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.02), v = Eigen::VectorXd::Zero(1);
  set_state(*m, d, q.data(), v.data());
  m->elements[0]->rest_states(*m, 0.0, d, d.x.data());
  EXPECT_EQ(d.x[0], 0.02);
  compute_forces(*m, 0.0, d);
  EXPECT_EQ(d.outputs[0], 0.0);
  EXPECT_EQ(d.xdot[0], 0.0);
  EXPECT_EQ(d.gen_force[0], 0.0);
}

}  // namespace
}  // namespace hstdyn

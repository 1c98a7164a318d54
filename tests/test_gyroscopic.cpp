// The spinning wheelset's gyroscopic moments against the closed form of a spinning rotor held by
// torsion springs in roll and yaw (stiffness k each, inertias I_x, I_z, spin momentum H = I_y Ω):
//   I_x φ̈ + k φ − H ψ̇ = 0,   I_z ψ̈ + k ψ + H φ̇ = 0,
// whose frequencies solve I_x I_z ω⁴ − (k (I_x + I_z) + H²) ω² + k² = 0: the spin splits the two
// equal-stiffness modes into a slow and a fast precession. The moments do no work: the energy of the
// rotor on its springs is constant.

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "hstdyn/forces/torsion_spring.hpp"
#include "hstdyn/model/data.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/track/track.hpp"
#include "rig_support.hpp"

namespace hstdyn {
namespace {

constexpr double kIx = 700, kIz = 900, kIy = 120, kSpin = 210, kK = 4e6;  // kg·m², rad/s, N·m/rad

std::shared_ptr<Model> spinning_rotor() {
  Body ground{"ground", BodyKind::carbody, 0, 1.0, Vec3::Ones(), Vec3::Zero(), test::moving({})};
  Body rotor{"wheelset1", BodyKind::wheelset, 1, 1500, Vec3(kIx, kIy, kIz), Vec3::Zero(), test::moving({kRoll, kYaw})};
  auto m = test::rig({ground, rotor});
  m->gyroscopic = {{1, kSpin}};
  const Attachment a = attach(*m, 0, Vec3::Zero()), b = attach(*m, 1, Vec3::Zero());
  test::add_element(*m, std::make_unique<TorsionSpring>("roll", a, b, kK, Vec3(1, 0, 0)));
  test::add_element(*m, std::make_unique<TorsionSpring>("yaw", a, b, kK, Vec3(0, 0, 1)));
  return m;
}

TEST(Gyroscopic, TheSpinSplitsTheRotorsModesAsTheClosedForm) {
  const auto m = spinning_rotor();
  Data d = make_data(*m);
  // The system is linear: the Jacobian by central differences is exact to rounding.
  Eigen::MatrixXd J(4, 4);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(4), fp(4), fm(4);
  for (int j = 0; j < 4; ++j) {
    const double h = 1e-6;
    y[j] = h;
    rhs(*m, 0, y.data(), fp.data(), d);
    y[j] = -h;
    rhs(*m, 0, y.data(), fm.data(), d);
    y[j] = 0;
    J.col(j) = (fp - fm) / (2 * h);
  }
  std::vector<double> found;
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(J);
  for (const auto& l : eigen.eigenvalues()) {
    EXPECT_NEAR(l.real(), 0.0, 1e-6 * std::abs(l));
    if (l.imag() > 0) found.push_back(l.imag());
  }
  ASSERT_EQ(found.size(), 2u);
  std::sort(found.begin(), found.end());
  const double H = kIy * kSpin, a = kIx * kIz, b = kK * (kIx + kIz) + H * H, c = kK * kK;
  const double slow = std::sqrt((b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
  const double fast = std::sqrt((b + std::sqrt(b * b - 4 * a * c)) / (2 * a));
  EXPECT_NEAR(found[0], slow, 1e-7 * fast);
  EXPECT_NEAR(found[1], fast, 1e-7 * fast);
  // Without the spin the modes would be √(k/I_x) and √(k/I_z): the split is the gyroscopic term's.
  EXPECT_LT(found[0], 0.9 * std::sqrt(kK / kIz));
  EXPECT_GT(found[1], 1.1 * std::sqrt(kK / kIx));
}

TEST(Gyroscopic, TheMomentsDoNoWork) {
  const auto m = spinning_rotor();
  Data d = make_data(*m);
  Eigen::VectorXd y(4), k1(4), k2(4), k3(4), k4(4);
  y << 0.002, -0.001, 0.03, 0.05;
  const auto energy = [&](const Eigen::VectorXd& s) {
    rhs(*m, 0, s.data(), k1.data(), d);
    return kinetic_energy(*m, 0, d) + potential_energy(*m, 0, d);
  };
  const double e0 = energy(y);
  const double h = 2e-6;
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    rhs(*m, 0, y.data(), k1.data(), d);
    rhs(*m, 0, Eigen::VectorXd(y + h / 2 * k1).data(), k2.data(), d);
    rhs(*m, 0, Eigen::VectorXd(y + h / 2 * k2).data(), k3.data(), d);
    rhs(*m, 0, Eigen::VectorXd(y + h * k3).data(), k4.data(), d);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    worst = std::max(worst, std::abs(energy(y) - e0));
  }
  EXPECT_LT(worst, 1e-9 * e0);
  // and the precession carried energy between roll and yaw: both moved.
  EXPECT_GT(std::abs(y[0]) + std::abs(y[1]), 1e-4);
}

}  // namespace
}  // namespace hstdyn

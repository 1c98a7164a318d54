// Energy conservation of the undamped model: with every damper removed and a smooth track, the sum
// of kinetic energy, the elements' potential energies and gravity's stays constant after an initial
// disturbance.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "hstdyn/io/simulation_inputs.hpp"
#include "hstdyn/forces/force_element.hpp"
#include "hstdyn/model/data.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "test_support.hpp"

namespace hstdyn {
namespace {

TEST(Energy, UndampedModelConservesTotalEnergy) {
  Scenario sc = test::healthy_scenario({"track.enabled=false", "track.runin_m=0", "solver.rtol=1e-10",
                                        "solver.atol_position_m=1e-13", "solver.atol_velocity_m_s=1e-10"});
  test::undamped(sc.vehicle);
  Simulation sim = make_simulation(sc);
  const Model& m = sim.model();
  // Kick every body: a velocity along each coordinate, and a displacement of the car body.
  Eigen::VectorXd y0 = test::kicked(sim);
  y0[m.bodies[Model::carbody()].index[kZ]] += 0.01;

  const auto [worst, T0] = test::energy_drift(sim, y0, 0.5);
  // Relative to the kinetic energy put in (the total includes an arbitrary gravity datum).
  EXPECT_LT(worst, 1e-6 * T0) << "T0 = " << T0 << " J";
}

TEST(Energy, DampersDissipate) {
  Scenario sc = test::healthy_scenario({"track.enabled=false", "track.runin_m=0"});
  Simulation sim = make_simulation(sc);
  const Model& m = sim.model();
  const int n = m.nq;
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(2 * n);
  y0.head(n) = sim.statics().q;
  for (int i = 0; i < n; ++i) y0[n + i] = 0.01;
  Data d = make_data(m);
  double previous = 1e300;
  bool decreasing = true;
  sim.integrate(y0, 0.2, 200, [&](double t, const Eigen::VectorXd& y) {
    set_state(m, d, y.data(), y.data() + n);
    const double E = kinetic_energy(m, t, d) + potential_energy(m, t, d);
    decreasing = decreasing && E <= previous + 1e-9 * std::abs(previous);
    previous = E;
  });
  EXPECT_TRUE(decreasing);
}

// The elements' powers against the work rate of the forces they apply: at any state, the kinetic
// energy's rate vᵀQ (Q the generalized force, all elements and gravity) equals Σ power + gravity's
// −Σ m g v_z, each computed its own way. With dampers, a rough track (the rail moves under the
// wheels) and roller bearings.
TEST(Energy, ElementPowersAddUpToTheWorkRate) {
  for (const char* bearing : {"linear", "hertz-roller"}) {
    Scenario sc = test::healthy_scenario({std::string("bearing.model=") + bearing});
    Simulation sim = make_simulation(sc);
    const Model& m = sim.model();
    const int n = m.nq;
    Data d = make_data(m);
    Eigen::VectorXd q = sim.statics().q, v(n);
    for (int i = 0; i < n; ++i) v[i] = 0.01 * std::sin(1.7 * i + 0.3);
    const double t = 0.3 * sim.t_start();
    set_state(m, d, q.data(), v.data());
    compute_forces(m, t, d);
    const double rate = v.dot(d.gen_force);
    double sum = 0, scale = 0;
    for (const auto& e : m.elements) {
      const double p = e->power(m, t, d);
      sum += p;
      scale += std::abs(p);
    }
    for (const Body& b : m.bodies) {
      const double pg = -b.mass * m.gravity * d.v[b.offset + kZ];
      sum += pg;
      scale += std::abs(pg);
    }
    EXPECT_NEAR(sum, rate, 1e-12 * scale) << bearing;
    EXPECT_GT(scale, 0);
  }
}

}  // namespace
}  // namespace hstdyn

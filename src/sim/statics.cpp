#include "hstdyn/sim/statics.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include <Eigen/LU>

#include "hstdyn/bearing/bearing_model.hpp"
#include "hstdyn/contact/contact_table.hpp"
#include "hstdyn/forces/force_element.hpp"
#include "hstdyn/forces/wheel_rail_contact.hpp"
#include "hstdyn/model/data.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/solver/cvode_integrator.hpp"
#include "hstdyn/track/track.hpp"

namespace hstdyn {

namespace {

// The elements' internal states at rest with the bodies at d's displacements: at equilibrium they
// follow from q (a Maxwell element's damper takes up the whole elongation), so the solve's unknowns
// are the coordinates alone.
void rest_states(const Model& m, double t, Data& d) {
  for (const auto& e : m.elements)
    if (e->state_count() > 0) e->rest_states(m, t, d, d.x.data() + e->state_offset());
}

Eigen::VectorXd generalized_force(const Model& m, double t, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& v, Data& d) {
  set_state(m, d, q.data(), v.data());
  if (m.nx > 0) {
    set_frames(m, t, d);  // the rest states read the points' displacements, frames included
    rest_states(m, t, d);
  }
  compute_forces(m, t, d);
  return d.gen_force;
}

// The first car of each group of cars that no coupler stiff along `axis` joins, front first: one pass
// over the couplings marks the cars joined to the car ahead, one over the cars reads the marks.
std::vector<std::size_t> group_starts(const Model& m, int axis) {
  const int cars = static_cast<int>(m.cars.size());
  std::vector<char> joined_ahead(m.cars.size(), 0);
  for (const Model::Coupling& j : m.couplings)
    if (j.k[axis] > 0 && j.front >= 0 && j.front + 1 < cars) joined_ahead[static_cast<std::size_t>(j.front + 1)] = 1;
  std::vector<std::size_t> starts{0};
  for (std::size_t c = 1; c < m.cars.size(); ++c)
    if (!joined_ahead[c]) starts.push_back(c);
  return starts;
}

// Column step of the central differences: small against the contact compression (~60 µm) and
// large against round-off on forces of ~1e5 N.
constexpr double kStep = 1e-8;

}  // namespace

std::vector<Eigen::VectorXd> rigid_modes(const Model& m, double t, const Eigen::VectorXd& q) {
  // The candidates: every rigid body translated alike along one axis. One that no element resists leaves
  // the generalized forces unchanged.
  Data d = make_data(m);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nq);
  const Eigen::VectorXd Q0 = generalized_force(m, t, q, v, d);
  const double force_scale = m.total_mass() * m.gravity;
  std::vector<Eigen::VectorXd> modes;
  // The bodies [first, end) translated alike along axis, if no element resists it.
  const auto free_translation = [&](int axis, int first, int end) -> std::optional<Eigen::VectorXd> {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(m.nq);
    for (int i = first; i < end; ++i) {
      const Body& b = m.bodies[static_cast<std::size_t>(i)];
      if (b.rigid() && b.index[axis] >= 0) u[b.index[axis]] = 1.0;
    }
    if (u.norm() == 0) return std::nullopt;
    u /= u.norm();
    constexpr double h = 1e-6;  // m: large against round-off, small against any element's reach
    const Eigen::VectorXd dQ = generalized_force(m, t, q + h * u, v, d) - Q0;
    if (dQ.lpNorm<Eigen::Infinity>() <= 1e-9 * force_scale) return u;
    return std::nullopt;
  };
  for (int axis : {kX, kY, kZ}) {
    const auto whole = free_translation(axis, 0, static_cast<int>(m.bodies.size()));
    if (!whole) continue;
    // In a train, the groups of cars that no coupler stiff along the axis joins move apart, one mode
    // each (told by the couplers, not by a force threshold a soft coupler would pass).
    const std::vector<std::size_t> group_start = group_starts(m, axis);
    std::vector<Eigen::VectorXd> groups;
    for (std::size_t g = 0; g < group_start.size() && group_start.size() > 1; ++g) {
      const std::size_t end_car = g + 1 < group_start.size() ? group_start[g + 1] : m.cars.size();
      if (const auto u = free_translation(axis, m.cars[group_start[g]].first_body, m.cars[end_car - 1].end_body))
        groups.push_back(*u);
    }
    if (group_start.size() > 1 && groups.size() == group_start.size()) {
      modes.insert(modes.end(), groups.begin(), groups.end());
    } else {
      modes.push_back(*whole);
    }
  }
  // And single coordinates that no force depends on at rest: a wheelset's spin angle (full3d's pitch).
  for (const auto& b : m.bodies) {
    if (b.kind != BodyKind::wheelset || !b.rigid() || b.index[kPitch] < 0) continue;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(m.nq);
    u[b.index[kPitch]] = 1.0;
    const Eigen::VectorXd dQ = generalized_force(m, t, q + 1e-3 * u, v, d) - Q0;
    if (dQ.lpNorm<Eigen::Infinity>() <= 1e-9 * force_scale) modes.push_back(u);
  }
  return modes;
}

void linearise(const Model& m, double t, const Eigen::VectorXd& q, Eigen::MatrixXd& K,
               Eigen::MatrixXd& C) {
  const int n = m.nq;
  Data d = make_data(m);
  K.resize(n, n);
  C.resize(n, n);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += kStep;
    qm[j] -= kStep;
    K.col(j) = -(generalized_force(m, t, qp, v, d) - generalized_force(m, t, qm, v, d)) / (2 * kStep);
    Eigen::VectorXd vp = v, vm = v;
    vp[j] += kStep;
    vm[j] -= kStep;
    C.col(j) = -(generalized_force(m, t, q, vp, d) - generalized_force(m, t, q, vm, d)) / (2 * kStep);
  }
}

namespace {

// Newton's method with backtracking on r(q) = Σ wᵢ Q_i(q) (the car body's x-equation replaced by
// x_carbody = 0), from q.
StaticEquilibrium newton(const std::vector<std::pair<const Model*, double>>& blend, double t,
                         Eigen::VectorXd q) {
  const Model& m = *blend.back().first;
  const int n = m.nq;
  std::vector<Data> data;
  for (const auto& b : blend) data.push_back(make_data(*b.first));
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  // Each rigid-body mode leaves one equation dependent on the others: it is replaced by holding the
  // first coordinate that carries the mode most (for the vehicle's longitudinal mode, the car body's
  // x) at zero.
  std::vector<int> held;
  for (const Eigen::VectorXd& u : rigid_modes(m, t, q)) {
    int i = 0;
    for (int j = 0; j < n; ++j)
      if (std::abs(u[j]) > std::abs(u[i])) i = j;
    held.push_back(i);
  }
  auto residual = [&](const Eigen::VectorXd& qq) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    for (std::size_t i = 0; i < blend.size(); ++i)
      r += blend[i].second * generalized_force(*blend[i].first, t, qq, v, data[i]);
    for (int i : held) r[i] = qq[i];
    return r;
  };

  StaticEquilibrium s;
  Eigen::VectorXd r = residual(q);
  const double force_scale = m.total_mass() * m.gravity;
  for (int it = 0; it < 60; ++it) {
    s.iterations = it;
    if (r.lpNorm<Eigen::Infinity>() < 1e-9 * force_scale) break;
    Eigen::MatrixXd J(n, n);
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += kStep;
      qm[j] -= kStep;
      J.col(j) = (residual(qp) - residual(qm)) / (2 * kStep);
    }
    const Eigen::VectorXd dq = J.partialPivLu().solve(-r);
    if (!dq.allFinite()) break;  // a singular Jacobian: no step to take
    // Backtracking keeps Newton from jumping to a state with wheels off the rail.
    double lambda = 1.0;
    Eigen::VectorXd qn = q + dq, rn = residual(qn);
    while (!(rn.norm() <= r.norm()) && lambda > 1e-4) {
      lambda *= 0.5;
      qn = q + lambda * dq;
      rn = residual(qn);
    }
    if (!rn.allFinite()) break;  // no step that keeps the forces finite
    q = qn;
    r = rn;
  }
  s.residual = r.lpNorm<Eigen::Infinity>();
  if (!(s.residual < 1e-9 * force_scale)) {
    int worst = 0;
    for (int i = 0; i < n; ++i)
      if (!(std::abs(r[i]) <= std::abs(r[worst]))) worst = i;
    // In a curve the two-point contact's switch between a flange's point and the tread's is a jump
    // of the forces Newton's method can stall on (docs/contact.md); the split tables share the load.
    const bool switching = m.contact_table && !m.contact_table->grid().split_tread && m.track &&
                           !m.track->layout().straight();
    throw SolverError("static equilibrium at t = " + std::to_string(t) + " s: Newton's method did "
                      "not converge (largest residual " + std::to_string(s.residual) + " on " +
                      m.coord_name(worst) + "). Likely cause: " +
                      (switching ? "in this curve, the contact's switch between a flange's point and the tread's "
                                   "(contact.points: two); contact.points: multi shares the load between them"
                                 : "a parameter out of its physical range (a stiffness, mass or Hertz constant "
                                   "orders of magnitude off)"),
                      t, "static equilibrium (Newton)", worst);
  }
  Data d = make_data(m);
  generalized_force(m, t, q, v, d);
  // An equilibrium with a wheel beyond its contact tables balances forces clamped at their edge,
  // not the state's: no equilibrium of the model.
  for (std::size_t w = 0; w < m.wheels.size(); ++w)
    if (m.wheels[w]->outside_tables(d))
      throw SolverError("static equilibrium at t = " + std::to_string(t) + " s: " + m.wheels[w]->name() +
                        "'s contact lies beyond the contact tables (its wheelset's lateral displacement or roll "
                        "relative to the rail). Likely cause: contact.lateral_range_mm or contact.roll_range_mrad "
                        "too small for this curve or cant",
                        t, "static equilibrium (contact tables)", -1);
  s.q = q;
  s.x = d.x;
  for (const WheelRailContact* w : m.wheels) s.wheel_load.push_back(w->load(d));
  for (const BearingElement* b : m.bearings) s.bearing_force.push_back(b->force(d));
  return s;
}

}  // namespace

StaticEquilibrium solve_static(const Model& m, double t) {
  // Start with every body lowered by the wheels' mean compression under an equal share of the
  // weight, so that the contacts carry load and the first Jacobian is regular.
  const double P0 = m.total_mass() * m.gravity / static_cast<double>(m.wheels.size());
  double delta0 = 0;
  for (const WheelRailContact* w : m.wheels) delta0 += w->deflection(P0) / static_cast<double>(m.wheels.size());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  for (const auto& b : m.bodies)
    if (b.rigid() && b.index[kZ] >= 0) q[b.index[kZ]] = -delta0;
  return newton({{&m, 1.0}}, t, q);
}

StaticEquilibrium solve_static(const Model& m, double t, const Model& easy, const Eigen::VectorXd& start) {
  // From the easy model's equilibrium to m's along r = (1 − λ) Q_easy + λ Q_m, in steps that halve
  // where Newton's method does not converge from the last state (the kinks of the creep laws and the
  // contacts' changes stall it on long steps) and grow again after a success.
  Eigen::VectorXd q = start;
  double lambda = 0, step = 0.25;
  constexpr double kMinStep = 1.0 / 256;
  for (;;) {
    const double next = std::min(1.0, lambda + step);
    try {
      StaticEquilibrium s = newton({{&easy, 1 - next}, {&m, next}}, t, q);
      if (next == 1.0) return s;
      q = s.q;
      lambda = next;
      step = std::min(0.25, 2 * step);
    } catch (const SolverError&) {
      if (step > kMinStep) {
        step *= 0.5;
        continue;
      }
      // The path meets a fold (its branch of equilibria turns back before λ = 1): Newton's method on
      // m alone, from the last state reached and then from the start, may find m's equilibrium on
      // another branch. Else the path's failure stands.
      const Eigen::VectorXd* from[] = {&q, &start};
      for (const Eigen::VectorXd* q0 : from) {
        try {
          return newton({{&m, 1.0}}, t, *q0);
        } catch (const SolverError&) {
        }
      }
      throw;
    }
  }
}

}  // namespace hstdyn

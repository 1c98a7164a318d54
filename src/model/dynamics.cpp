#include "hstdyn/model/dynamics.hpp"

#include <cmath>

#include "hstdyn/forces/force_element.hpp"
#include "hstdyn/track/track.hpp"

namespace hstdyn {

// Locked coordinates are zero in d.q and d.v from make_data() on, and nothing writes them.
void set_state(const Model& m, Data& d, const double* q, const double* v) {
  for (int i = 0; i < m.nq; ++i) {
    d.q[m.active_offset[i]] = q[i];
    d.v[m.active_offset[i]] = v[i];
  }
}

namespace {

// A body's weight and the centripetal force on it, in its track frame's axes (track/layout.hpp), N.
Vec3 weight_in_frame(const Model& m, const Body& body, const track::TrackPose& p) {
  const double sp = std::sin(p.cant), cp = std::cos(p.cant), ac = m.speed * m.speed * p.curvature;
  return body.mass * Vec3(0.0, -(m.gravity * sp + ac * cp), -m.gravity * cp + ac * sp);
}

// Off straight track: each body's weight in its frame's axes, and the frame's inertial forces
// (track/layout.hpp). Rigid bodies only (make_data refuses a modal body off straight track).
void frame_forces(const Model& m, double t, Data& d) {
  const track::Layout& layout = m.track->layout();
  const double V = m.speed;
  for (const Body& body : m.bodies) {
    const track::TrackPose p = layout.at(V * t + body.position.x());
    auto f = rigid_coords(d.f, body.offset);
    f.head<3>() = weight_in_frame(m, body, p);
    f.tail<3>() = Vec3(-body.inertia.x() * V * V * p.cant_accel, 0.0, -body.inertia.z() * V * V * p.curvature_rate);
  }
}

// A modal body's own forces on its modes: −K η − C η̇ − g P (model/body.hpp).
void modal_forces(const Model& m, Data& d) {
  for (const int b : m.modal_bodies) {
    const Body& body = m.bodies[static_cast<std::size_t>(b)];
    const BodyModes& modes = *body.modes;
    for (int k = 0; k < modes.size(); ++k) {
      const int i = body.offset + k;
      d.f[i] = -modes.stiffness(k) * d.q[i] - modes.damping(k) * d.v[i] - m.gravity * modes.weight_participation(k);
    }
  }
}

}  // namespace

Vec3 frame_specific_force(const Model& m, int b, double t) {
  const Body& body = m.bodies[static_cast<std::size_t>(b)];
  if (m.track->layout().straight()) return Vec3(0, 0, m.gravity);
  return -weight_in_frame(m, body, m.track->layout().at(m.speed * t + body.position.x())) / body.mass;
}

void set_frames(const Model& m, double t, Data& d) {
  d.framed = !m.track->layout().straight();
  if (!d.framed) return;
  const track::Layout& layout = m.track->layout();
  const double V = m.speed, s_c = V * t + m.bodies.front().position.x();  // the reference body's
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    const track::RelativePose r = layout.relative(s_c, V * t + m.bodies[b].position.x(), V);
    d.frame[b] << 0.0, r.lateral, r.vertical, r.cant, 0.0, r.heading;
    d.frame_rate[b] << 0.0, r.lateral_rate, r.vertical_rate, r.cant_rate, 0.0, r.heading_rate;
  }
}

void compute_forces(const Model& m, double t, Data& d) {
  set_frames(m, t, d);
  if (d.framed) {
    frame_forces(m, t, d);
  } else {
    for (const Body& body : m.bodies)
      if (body.rigid()) {
        auto f = rigid_coords(d.f, body.offset);
        f.setZero();
        f[kZ] = -body.mass * m.gravity;
      }
  }
  modal_forces(m, d);
  for (const auto& e : m.elements) e->add_forces(m, t, d);
  for (const Model::Spinning& g : m.gyroscopic) {
    const Body& body = m.bodies[static_cast<std::size_t>(g.body)];
    const double H = body.inertia.y() * g.spin;  // the spin's angular momentum, N·m·s
    d.f[body.offset + kRoll] += H * d.v[body.offset + kYaw];
    d.f[body.offset + kYaw] -= H * d.v[body.offset + kRoll];
  }
  // Restriction to the active coordinates: forces along locked ones are taken by constraints.
  for (int i = 0; i < m.nq; ++i) d.gen_force[i] = d.f[m.active_offset[i]];
}

void rhs(const Model& m, double t, const double* y, double* ydot, Data& d) {
  const int n = m.nq;
  set_state(m, d, y, y + n);
  for (int i = 0; i < m.nx; ++i) d.x[i] = y[2 * n + i];
  compute_forces(m, t, d);
  for (int i = 0; i < n; ++i) {
    ydot[i] = y[n + i];
    ydot[n + i] = d.gen_force[i] * m.inv_mass_diag[i];
  }
  for (int i = 0; i < m.nx; ++i) ydot[2 * n + i] = d.xdot[i];
}

double kinetic_energy(const Model& m, double t, const Data& d) {
  double T = 0;
  for (const Body& body : m.bodies)
    for (int c = 0; c < body.size(); ++c) {
      const double v = d.v[body.offset + c];
      T += 0.5 * body.coordinate_mass(c) * v * v;
    }
  for (const auto& e : m.elements) T += e->kinetic_energy(m, t, d);
  return T;
}

double potential_energy(const Model& m, double t, const Data& d) {
  double V = 0;
  const track::Layout& layout = m.track->layout();
  for (const Body& body : m.bodies) {
    if (!body.rigid()) {
      // Its strain energy and its weight's, ½ K η² + g P η.
      for (int k = 0; k < body.size(); ++k) {
        const double eta = d.q[body.offset + k];
        V += 0.5 * body.modes->stiffness(k) * eta * eta + m.gravity * body.modes->weight_participation(k) * eta;
      }
      continue;
    }
    const auto q = rigid_coords(d.q, body.offset);
    if (layout.straight()) {
      V += body.mass * m.gravity * q[kZ];
      continue;
    }
    // The weight and the centripetal force in the body's track frame, −F·u (constant on a circle).
    const track::TrackPose p = layout.at(m.speed * t + body.position.x());
    V -= weight_in_frame(m, body, p).dot(q.head<3>());
  }
  for (const auto& e : m.elements) V += e->potential_energy(m, t, d);
  return V;
}

}  // namespace hstdyn

#pragma once
/// @file
/// The force-element interface. An element reads body states from Data, adds its forces and moments
/// to Data::f, reports its potential energy and the power it delivers to the bodies (so that
/// energy-balance tests come for free), and owns its output channels: it declares them (outputs())
/// and writes their values into its slot of Data::outputs whenever it computes its forces.

#include <string>
#include <vector>

#include "hstdyn/model/data.hpp"

namespace hstdyn {

/// Σ_k Φ_k x_k over a modal body's coordinates x (its η or η̇) in one of Data's flat vectors: a
/// plain loop, so that the inline paths below hold no call.
inline Vec3 modal_sum(const Eigen::VectorXd& x, const Attachment& a) {
  Vec3 u = Vec3::Zero();
  for (Eigen::Index k = 0; k < a.shape.cols(); ++k) u += a.shape.col(k) * x[a.offset + k];
  return u;
}

namespace detail {
// The motion of point a from its body's coordinates x (Data::q or v) and, off straight track, its
// track frame's (Data::frame or frame_rate).
// Always inlined, as the three below: a call here costs the elements' inner loops more than the
// rigid path itself.
[[gnu::always_inline]] inline Vec3 point_motion(const Eigen::VectorXd& x, bool framed, const std::vector<Vec6>& frame,
                                                const Attachment& a) {
  Vec3 u;
  if (a.shape.cols() != 0) [[unlikely]] {
    u = modal_sum(x, a);
  } else {
    const auto c = rigid_coords(x, a.offset);
    u = a.rotates ? Vec3(c.head<3>() + c.tail<3>().cross(a.rho)) : Vec3(c.head<3>());
  }
  if (framed) u += frame[a.body].head<3>() + frame[a.body].tail<3>().cross(a.rho);
  return u;
}
}  // namespace detail

/// Displacement of attachment point a, vehicle axes, m: on a rigid body u + φ × ρ (small
/// rotations), on a modal one Φ(ρ) η (model/body.hpp); off straight track plus that of the body's
/// track frame, e + ε × ρ (track/layout.hpp).
[[gnu::always_inline]] inline Vec3 point_displacement(const Data& d, const Attachment& a) { return detail::point_motion(d.q, d.framed, d.frame, a); }
/// Velocity of attachment point a, m/s.
[[gnu::always_inline]] inline Vec3 point_velocity(const Data& d, const Attachment& a) { return detail::point_motion(d.v, d.framed, d.frame_rate, a); }
/// Applies force F (N, vehicle axes) at attachment point a: on a rigid body force F and moment
/// ρ × F, on a modal one Φᵀ F.
[[gnu::always_inline]] inline void apply_force(Data& d, const Attachment& a, const Vec3& F) {
  if (a.shape.cols() != 0) [[unlikely]] {
    for (Eigen::Index k = 0; k < a.shape.cols(); ++k) d.f[a.offset + k] += a.shape.col(k).dot(F);
    return;
  }
  auto f = rigid_coords(d.f, a.offset);
  f.head<3>() += F;
  if (a.rotates) f.tail<3>() += a.rho.cross(F);
}

/// An output channel an element offers: its name (docs/channels.md), unit, and the group it is
/// listed in (channels of a group stand together, groups in the order they first appear), and
/// whether the default channel set holds it.
struct ElementOutput {
  std::string name;
  std::string unit;
  std::string group;
  bool in_default = true;
};

/// An internal state an element carries, integrated with the bodies (a damper's elongation in a
/// Maxwell element): its name and unit ("m" and "rad" take the position tolerance, others the
/// velocity's).
struct ElementState {
  std::string name;
  std::string unit;
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;
  /// Adds this element's forces at time t (s) to d.f, from d.q and d.v, and writes its outputs.
  virtual void add_forces(const Model& m, double t, Data& d) const = 0;
  /// Potential energy stored in the element, J (0 for a purely dissipative one).
  virtual double potential_energy(const Model& m, double t, const Data& d) const = 0;
  /// Power of the element's forces on the bodies, Σ F·v over its attachment points, W.
  virtual double power(const Model& m, double t, const Data& d) const = 0;
  /// Kinetic energy of masses the element carries in its states (a flexible rail's), J.
  virtual double kinetic_energy(const Model& /*m*/, double /*t*/, const Data& /*d*/) const { return 0; }
  virtual std::string name() const = 0;
  /// The channels it offers, in the order of its slot in Data::outputs.
  virtual std::vector<ElementOutput> outputs() const { return {}; }

  /// Its internal states, in the order of its slot in Data::x; add_forces writes their rates into
  /// the same slot of Data::xdot.
  virtual std::vector<ElementState> states() const { return {}; }
  /// How many: states().size(), without building their names.
  virtual int state_count() const { return static_cast<int>(states().size()); }
  /// The states at rest at time t (s) with the bodies at d's displacements (the static equilibrium's).
  virtual void rest_states(const Model& /*m*/, double /*t*/, const Data& /*d*/, double* /*x*/) const {}
  /// Appends the times in (t0, t1] (s) at which its force changes abruptly (a defect's edges), so
  /// that the integrator stops there instead of stepping across them; none by default.
  virtual void breakpoints(double /*t0*/, double /*t1*/, std::vector<double>& /*out*/) const {}
  /// Appends the times in (t0, t1] (s) at which it sets its states anew (a flexible rail's window
  /// moving on, forces/rail_window.hpp): breakpoints after which the integrator restarts.
  virtual void restarts(double /*t0*/, double /*t1*/, std::vector<double>& /*out*/) const {}
  /// Sets its states x (its slot of the state) at time t, a restart time of its own or another
  /// element's (then it leaves them).
  virtual void jump_states(const Model& /*m*/, double /*t*/, double* /*x*/) const {}

  /// Scratch space it needs in Data::work while it computes its forces, doubles.
  virtual int workspace_size() const { return 0; }

  /// Where its outputs start in Data::outputs, its states in Data::x and its scratch in Data::work;
  /// set once, when the model is built.
  int output_offset() const { return output_offset_; }
  int state_offset() const { return state_offset_; }
  void place(int output_offset, int state_offset, int work_offset = 0) {
    output_offset_ = output_offset;
    state_offset_ = state_offset;
    work_offset_ = work_offset;
  }

 protected:
  double* output_slot(Data& d) const { return d.outputs.data() + output_offset_; }
  const double* output_slot(const Data& d) const { return d.outputs.data() + output_offset_; }
  const double* state_slot(const Data& d) const { return d.x.data() + state_offset_; }
  double* state_rate_slot(Data& d) const { return d.xdot.data() + state_offset_; }
  double* work_slot(Data& d) const { return d.work.data() + work_offset_; }

 private:
  int output_offset_ = 0, state_offset_ = 0, work_offset_ = 0;
};

}  // namespace hstdyn

#pragma once
/// @file
/// Equations of motion. The coordinates are those of each body's centre of mass and small rotations
/// about it, in the body's track frame (track/layout.hpp: on straight track, the vehicle frame),
/// along principal axes parallel to the frame's, so the mass matrix is diagonal:
///   M q̈ = Σ_elements Qₑ(q, q̇, t) − M g e_z            (straight track)
///   M q̈ = Σ_elements Qₑ(q, q̇, t) + M g_f − M a_f − I α_f   (a layout: the weight g_f, the frame's
///                                                          acceleration a_f and angular one α_f)
/// where Qₑ is an element's generalized force (force, and moment ρ × F about the centre of mass,
/// restricted to the active coordinates). docs/model.md derives it.

#include "hstdyn/model/data.hpp"

namespace hstdyn {

/// Scatters the active coordinates q and rates v (arrays of m.nq) into the per-body states of d.
void set_state(const Model& m, Data& d, const double* q, const double* v);

/// Sets the bodies' track frames at time t (d.framed, d.frame, d.frame_rate; track/layout.hpp), which
/// the elements' point displacements add: compute_forces does it first; whoever reads displacements
/// before it (the static solve's rest states) calls it.
void set_frames(const Model& m, double t, Data& d);

/// Computes every force at time t from d.q, d.v: fills d.f, the element outputs, and d.gen_force.
void compute_forces(const Model& m, double t, Data& d);

/// State derivative: y = [q; v; x], ẏ = [v; M⁻¹ Q; ẋ] (x the elements' internal states, ẋ their
/// rates). Allocates nothing.
void rhs(const Model& m, double t, const double* y, double* ydot, Data& d);

/// The specific force of body b's track frame at time t, in the frame's axes (m/s²): what an
/// accelerometer resting in the frame measures, −(gravity + the frame's centripetal acceleration),
/// (0, g sin φ + V²κ cos φ, g cos φ − V²κ sin φ); (0, 0, g) on straight track.
Vec3 frame_specific_force(const Model& m, int b, double t);

/// Kinetic energy ½ q̇ᵀ M q̇ of d's state, J.
double kinetic_energy(const Model& m, double t, const Data& d);
/// Potential energy of every element plus gravity's Σ m g z (on a circular layout, of the weight and
/// the centripetal force in each body's track frame), J, at time t.
double potential_energy(const Model& m, double t, const Data& d);

}  // namespace hstdyn

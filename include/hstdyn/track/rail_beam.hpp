#pragma once
/// @file
/// The rail as a Timoshenko beam in finite elements (docs/flexible-track.md): the "interdependent
/// interpolation" element of Friedman and Kosmatka, Comput. Struct. 47 (1993) 473–481, whose shape
/// functions solve the static Timoshenko equations exactly, so that the mesh carries no shear locking
/// and a load at a node deflects it as the exact beam does. Two degrees of freedom per node: w, the
/// vertical displacement (m, up), and θ, the section's rotation (rad). With Φ = 12 EI/(κGA h²) on an
/// element of length h, from node 1 at ξ = 0 to node 2 at ξ = 1 (ξ = x/h):
///   K = EI/((1+Φ) h³) [12, 6h, −12, 6h; 6h, (4+Φ)h², −6h, (2−Φ)h²; ...]  (N/m, N, N·m),
///   w(ξ) = N(ξ)·[w₁, θ₁, w₂, θ₂] with N₁ = (2ξ³ − 3ξ² − Φξ + 1 + Φ)/(1+Φ), N₂ = h(ξ³ − (2+Φ/2)ξ²
///   + (1+Φ/2)ξ)/(1+Φ), N₃ = (−2ξ³ + 3ξ² + Φξ)/(1+Φ), N₄ = h(ξ³ − (1−Φ/2)ξ² − (Φ/2)ξ)/(1+Φ);
/// the mass matrix is consistent with those shapes, translational (m per length) and rotary (ρI).
/// Φ = 0 is the Euler–Bernoulli element. A point load between nodes deflects the beam more than the
/// nodes' interpolation says: the rest, exact in statics, is the local compliance of the load's point
/// in its element with both nodes held (local_compliance), which a contact puts in series with Hertz.

#include <Eigen/Core>

namespace hstdyn::track {

/// A rail's section, SI: bending stiffness EI (N·m²), shear stiffness κGA (N), mass per length m
/// (kg/m), rotary inertia per length ρI (kg·m).
struct RailSection {
  double EI = 0;
  double kGA = 0;
  double mass = 0;
  double rotary_inertia = 0;
  /// Φ of an element of length h (0 for an Euler–Bernoulli beam, kGA infinite).
  double phi(double h) const { return kGA > 0 ? 12 * EI / (kGA * h * h) : 0.0; }
};

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

/// The element's stiffness matrix, order [w₁, θ₁, w₂, θ₂].
Matrix4 beam_stiffness(const RailSection& s, double h);
/// Its consistent mass matrix, translational and rotary.
Matrix4 beam_mass(const RailSection& s, double h);
/// The shape functions at ξ ∈ [0, 1]: w(ξ) = N·[w₁, θ₁, w₂, θ₂].
Vector4 beam_shape(const RailSection& s, double h, double xi);
/// The static compliance (m/N) at ξ of the element with both nodes clamped: two exact sub-elements
/// condensed onto the load's point; 0 at the nodes. Smooth in ξ.
double local_compliance(const RailSection& s, double h, double xi);

/// The pinned–pinned frequency (Hz) of the beam on supports spaced d: the lower root of
/// m ρI ω⁴ − [m κGA + (m EI + κGA ρI) k²] ω² + EI κGA k⁴ = 0 with k = π/d (Timoshenko's beam with
/// rotary inertia, simply supported over one span); √(EI/m) k²/2π for Euler–Bernoulli.
double pinned_pinned_frequency(const RailSection& s, double d);

}  // namespace hstdyn::track

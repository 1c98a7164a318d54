#include "hstdyn/track/rail_beam.hpp"

#include <cmath>
#include <numbers>

namespace hstdyn::track {

Matrix4 beam_stiffness(const RailSection& s, double h) {
  const double P = s.phi(h), c = s.EI / ((1 + P) * h * h * h);
  Matrix4 K;
  K << 12, 6 * h, -12, 6 * h,                          //
      6 * h, (4 + P) * h * h, -6 * h, (2 - P) * h * h,  //
      -12, -6 * h, 12, -6 * h,                          //
      6 * h, (2 - P) * h * h, -6 * h, (4 + P) * h * h;
  return c * K;
}

Matrix4 beam_mass(const RailSection& s, double h) {
  const double P = s.phi(h), P2 = P * P;
  // Translational inertia, m ∫ NᵀN dx.
  const double a1 = 70 * P2 + 147 * P + 78, a2 = (35 * P2 + 77 * P + 44) * h / 4, a3 = 35 * P2 + 63 * P + 27,
               a4 = (35 * P2 + 63 * P + 26) * h / 4, a5 = (7 * P2 + 14 * P + 8) * h * h / 4,
               a6 = (7 * P2 + 14 * P + 6) * h * h / 4;
  Matrix4 Mt;
  Mt << a1, a2, a3, -a4,  //
      a2, a5, a4, -a6,    //
      a3, a4, a1, -a2,    //
      -a4, -a6, -a2, a5;
  // Rotary inertia, ρI ∫ N_θᵀN_θ dx over the sections' rotations.
  const double b1 = 36, b2 = (15 * P - 3) * h, b3 = (10 * P2 + 5 * P + 4) * h * h, b4 = (5 * P2 - 5 * P - 1) * h * h;
  Matrix4 Mr;
  Mr << b1, -b2, -b1, -b2,  //
      -b2, b3, b2, b4,      //
      -b1, b2, b1, b2,      //
      -b2, b4, b2, b3;
  return s.mass * h / (210 * (1 + P) * (1 + P)) * Mt + s.rotary_inertia / (30 * (1 + P) * (1 + P) * h) * Mr;
}

Vector4 beam_shape(const RailSection& s, double h, double xi) {
  const double P = s.phi(h), x2 = xi * xi, x3 = x2 * xi;
  return Vector4(2 * x3 - 3 * x2 - P * xi + 1 + P, h * (x3 - (2 + P / 2) * x2 + (1 + P / 2) * xi),
                 -2 * x3 + 3 * x2 + P * xi, h * (x3 - (1 - P / 2) * x2 - (P / 2) * xi)) /
         (1 + P);
}

double local_compliance(const RailSection& s, double h, double xi) {
  const double a = xi * h, b = (1 - xi) * h;
  if (!(a > 1e-12 * h && b > 1e-12 * h)) return 0.0;
  const double g = s.kGA > 0 ? 12 * s.EI / s.kGA : 0.0;
  // The far node of each sub-element held: their stiffness at the load's point (w, θ), summed.
  const double ca = s.EI / (a * a * a + g * a), cb = s.EI / (b * b * b + g * b);
  const double k11 = 12 * (ca + cb), k12 = 6 * (cb * b - ca * a), k22 = ca * (4 * a * a + g) + cb * (4 * b * b + g);
  return k22 / (k11 * k22 - k12 * k12);
}

double pinned_pinned_frequency(const RailSection& s, double d) {
  const double k = std::numbers::pi / d, k2 = k * k, m = s.mass;
  if (!(s.kGA > 0) || !(s.rotary_inertia > 0)) return std::sqrt(s.EI / m) * k2 / (2 * std::numbers::pi);
  const double a = m * s.rotary_inertia, b = m * s.kGA + (m * s.EI + s.kGA * s.rotary_inertia) * k2,
               c = s.EI * s.kGA * k2 * k2;
  // The lower root of a Ω² − b Ω + c = 0 in Ω = ω², in the form that keeps its digits.
  const double omega2 = 2 * c / (b + std::sqrt(b * b - 4 * a * c));
  return std::sqrt(omega2) / (2 * std::numbers::pi);
}

}  // namespace hstdyn::track

#pragma once
// The paper's impulses in closed form, shared by the tests (docs/bearing-faults.md; eqs. (2)-(4) of
// the seed paper): a bearing's static load, the contact speed of pure rolling, the impulse's size and
// duration, and when and at which angle each fault's impacts come. Evaluated here from the formulas,
// not with the library's kinematics.

#include <cmath>
#include <numbers>

#include "hstdyn/io/scenario.hpp"
#include "spectral_lines.hpp"

namespace hstdyn::test {

/// The static load of each bearing of the symmetric car on straight level track, N: an eighth of
/// the car's weight, less half a wheelset's, which its wheels carry without the bearings.
inline double static_bearing_load(const Scenario& sc) {
  const VehicleParams& v = sc.vehicle;
  const double mass = v.carbody.mass + 2 * v.bogie.mass + 4 * v.wheelset.mass + 8 * v.axlebox.mass;
  return mass * v.gravity / 8 - v.wheelset.mass * v.gravity / 2;
}

/// Contact speed of pure rolling, m/s: v = ω_s D_pm (1 − r²)/4 with r = (B_d/D_pm) cos α, the same on
/// either race and on a roller, so that every fault's impulse lasts Δt = d/v.
inline double contact_speed(const Scenario& sc) {
  const auto& b = sc.vehicle.bearing;
  const double r = b.roller_diameter / b.pitch_diameter * std::cos(b.kinematic_contact_angle);
  return 2 * std::numbers::pi * kinematic_lines(sc).fs * b.pitch_diameter * (1 - r * r) / 4;
}

/// F_T(ψ) = F_S + F_D of eqs. (2)-(4), N, for an impact at ψ from the load-zone centre: zero outside
/// the load zone (ε = 0.5, ±90°).
inline double impulse_size(const Scenario& sc, double psi) {
  const auto& b = sc.vehicle.bearing;
  const double d = sc.faults.front().width;
  const double base = 1 - (1 - std::cos(psi)) / (2 * 0.5);
  if (base <= 0) return 0;
  const double FS = 5 * static_bearing_load(sc) / (b.rollers_per_row * std::cos(b.contact_angle_outer)) *
                    std::pow(base, 10.0 / 9);
  return FS * (2 + 0.96 * (10.0 / 28) * sc.vehicle.gravity * b.roller_diameter * std::pow(d / b.roller_diameter, 2));
}

/// cos α of the contact impact n acts in, whose radial share the vertical model sees: the outer
/// race's α_o, the inner race's α_i, a roller's α_o on its even impacts (facing the outer race) and
/// α_i on its odd ones.
inline double radial_share(const Scenario& sc, long n) {
  const auto& b = sc.vehicle.bearing;
  const bool outer = sc.faults.front().type == FaultType::outer || (sc.faults.front().type == FaultType::roller && n % 2 == 0);
  return std::cos(outer ? b.contact_angle_outer : b.contact_angle_inner);
}

/// A fault's impacts: at t_n = first + n·period (simulation time, s), each at angle(t_n) from the
/// load-zone centre. With ω_s, ω_c, ω_b the shaft, cage and roller spin rates and φ₀ = phase:
/// - outer race: roller j at φ₀ + ω_c t + 2πj/Z meets the defect at ψ_d = position;
/// - inner race: the defect at φ₀ + ω_s t meets roller j at ω_c t + 2πj/Z;
/// - roller: its defect faces the outer race at spin angle 2πn and the inner race at π + 2πn, while
///   the roller is at φ₀ + ω_c t.
struct Impacts {
  FaultType type = FaultType::none;
  double first = 0, period = 0, duration = 0;  // s
  double position = 0, phase = 0, w_s = 0, w_c = 0;
  double time(long n) const { return first + static_cast<double>(n) * period; }
  double angle(double t) const {
    const double a = type == FaultType::outer   ? position
                     : type == FaultType::inner ? phase + w_s * t
                                                : phase + w_c * t;
    return std::remainder(a, 2 * std::numbers::pi);
  }
};

inline Impacts impacts(const Scenario& sc) {
  const Lines l = kinematic_lines(sc);
  Impacts m;
  m.type = sc.faults.front().type;
  m.position = sc.faults.front().position;
  m.phase = sc.faults.front().phase;
  m.w_s = 2 * std::numbers::pi * l.fs;
  m.w_c = 2 * std::numbers::pi * l.ftf;
  m.duration = sc.faults.front().width / contact_speed(sc);
  if (m.type == FaultType::outer) {
    m.first = (m.position - m.phase) / m.w_c;
    m.period = 1 / l.bpfo;
  } else if (m.type == FaultType::inner) {
    m.first = -m.phase / (m.w_s - m.w_c);
    m.period = 1 / l.bpfi;
  } else {
    m.period = 1 / (2 * l.bsf);
  }
  return m;
}

}  // namespace hstdyn::test

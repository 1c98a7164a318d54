#pragma once
/// @file
/// A Maxwell element: a spring of stiffness k (N/m) in series with a damper, along a fixed unit
/// direction e (vehicle axes) between attachment points A and B, as a yaw damper with its rubber end
/// mountings. The damper is viscous, F = c ż (c in N·s/m; the law `maxwell`), or follows a
/// force–velocity curve F = f(ż) (forces/damper_curve.hpp; the law `maxwell-curve`: a bilinear
/// damper with blow-off, a tabulated one). With Δ = e·(d_B − d_A) the elongation (m) and z the
/// damper's own (m, the element's internal state), the series force F (N, tension positive) and the
/// state's rate are
///   F = k (Δ − z),   ż = f⁻¹(F)   (= F / c for the viscous damper),
/// F acting on A along +e and on B along −e. Stored energy V = ½ k (Δ − z)²; the damper dissipates
/// F ż ≥ 0. At rest the damper has taken up the whole elongation: z = Δ, F = 0 (a Maxwell element
/// carries no static load). Its output <name>_f is F (N).

#include <vector>

#include "hstdyn/core/parameters.hpp"
#include "hstdyn/forces/damper_curve.hpp"
#include "hstdyn/forces/force_element.hpp"

namespace hstdyn {

struct ElementLaw;

/// A Maxwell element's group (yaw_damper, lateral_damper): series_stiffness_N_per_m, damping_N_s_per_m.
struct MaxwellParams {
  double k = 0;  ///< series stiffness, N/m
  double c = 0;  ///< damping, N·s/m
};
const ParameterTable<MaxwellParams>& maxwell_parameters();
/// The law `maxwell`, along the connection's direction.
const ElementLaw& maxwell_law();

/// A Maxwell element's group of a force–velocity curve: series_stiffness_N_per_m, and the curve's
/// points velocity_m_per_s and force_N (forces/damper_curve.hpp).
struct MaxwellCurveParams {
  double k = 0;                   ///< series stiffness, N/m
  std::vector<double> velocity;   ///< the damper's elongation rate at the points, m/s
  std::vector<double> force;      ///< its force there, N
};
const ParameterTable<MaxwellCurveParams>& maxwell_curve_parameters();
/// The law `maxwell-curve`, along the connection's direction.
const ElementLaw& maxwell_curve_law();

class MaxwellDamper final : public ForceElement {
 public:
  /// @param k  series stiffness, N/m (> 0)
  /// @param c  damping, N·s/m (> 0)
  /// @param e  unit direction, vehicle axes
  MaxwellDamper(std::string name, Attachment a, Attachment b, double k, double c, Vec3 e);
  /// @param curve  the damper's force against its elongation rate
  MaxwellDamper(std::string name, Attachment a, Attachment b, double k, DamperCurve curve, Vec3 e);
  void add_forces(const Model& m, double t, Data& d) const override;
  double potential_energy(const Model& m, double t, const Data& d) const override;
  /// −F Δ̇.
  double power(const Model& m, double t, const Data& d) const override;
  std::string name() const override { return name_; }
  std::vector<ElementOutput> outputs() const override;
  std::vector<ElementState> states() const override;
  void rest_states(const Model& m, double t, const Data& d, double* x) const override;

 private:
  double elongation(const Data& d) const;
  std::string name_;
  Attachment a_, b_;
  double k_;
  DamperCurve curve_;
  Vec3 e_;
};

}  // namespace hstdyn

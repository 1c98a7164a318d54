#include "hstdyn/forces/maxwell_damper.hpp"

#include <limits>
#include <stdexcept>

#include "hstdyn/forces/element_laws.hpp"

namespace hstdyn {

const ParameterTable<MaxwellParams>& maxwell_parameters() {
  static const ParameterTable<MaxwellParams> t = [] {
    constexpr ParameterRange positive{0, std::numeric_limits<double>::infinity(), true, false};
    ParameterTable<MaxwellParams> p;
    p.real("series_stiffness_N_per_m", "N/m", 1, positive, &MaxwellParams::k, "stiffness in series with the damper")
        .real("damping_N_s_per_m", "N·s/m", 1, positive, &MaxwellParams::c, "the damper's viscous rate");
    return p;
  }();
  return t;
}

const ParameterTable<MaxwellCurveParams>& maxwell_curve_parameters() {
  static const ParameterTable<MaxwellCurveParams> t = [] {
    using M = MaxwellCurveParams;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    ParameterTable<M> p;
    p.real("series_stiffness_N_per_m", "N/m", 1, {0, kInf, true, false}, &M::k, "stiffness in series with the damper")
        .reals("velocity_m_per_s", "m/s", 1, {-100, 100}, &M::velocity,
               "the curve's points: the damper's elongation rate, increasing; from 0 for an odd curve")
        .reals("force_N", "N", 1, {-1e7, 1e7}, &M::force, "the damper's force at those rates, increasing, 0 at 0");
    return p;
  }();
  return t;
}

const ElementLaw& maxwell_curve_law() {
  static const ElementLaw law{
      "maxwell-curve", 2, false, true, {}, [] { return ParameterBlock(maxwell_curve_parameters()); },
      [](const ConnectionLayout& c, const ElementContext& x) -> std::unique_ptr<ForceElement> {
        const auto& p = law_parameters<MaxwellCurveParams>(c, x);
        return std::make_unique<MaxwellDamper>(c.name, x.points[0], x.points[1], p.k,
                                               DamperCurve(p.velocity, p.force), connection_direction(c));
      },
      [](const ParameterBlock& b) -> std::optional<ParameterProblem> {
        const auto& p = b.as<MaxwellCurveParams>();
        if (const auto problem = DamperCurve::check(p.velocity, p.force))
          return ParameterProblem{problem->in_velocities ? "velocity_m_per_s" : "force_N", problem->message};
        return std::nullopt;
      }};
  return law;
}

const ElementLaw& maxwell_law() {
  static const ElementLaw law{
      "maxwell", 2, false, true, {}, [] { return ParameterBlock(maxwell_parameters()); },
      [](const ConnectionLayout& c, const ElementContext& x) -> std::unique_ptr<ForceElement> {
        const auto& p = law_parameters<MaxwellParams>(c, x);
        return std::make_unique<MaxwellDamper>(c.name, x.points[0], x.points[1], p.k, p.c, connection_direction(c));
      }};
  return law;
}

MaxwellDamper::MaxwellDamper(std::string name, Attachment a, Attachment b, double k, DamperCurve curve, Vec3 e)
    : name_(std::move(name)), a_(a), b_(b), k_(k), curve_(std::move(curve)), e_(e.normalized()) {
  if (!(k > 0)) throw std::invalid_argument("MaxwellDamper: needs k > 0");
}

MaxwellDamper::MaxwellDamper(std::string name, Attachment a, Attachment b, double k, double c, Vec3 e)
    : MaxwellDamper(std::move(name), a, b, k, DamperCurve::linear(c > 0 ? c : -1), e) {}

double MaxwellDamper::elongation(const Data& d) const {
  return e_.dot(point_displacement(d, b_) - point_displacement(d, a_));
}

void MaxwellDamper::add_forces(const Model&, double, Data& d) const {
  const double F = k_ * (elongation(d) - state_slot(d)[0]);
  state_rate_slot(d)[0] = curve_.velocity(F);
  output_slot(d)[0] = F;
  apply_force(d, a_, F * e_);
  apply_force(d, b_, -F * e_);
}

double MaxwellDamper::potential_energy(const Model&, double, const Data& d) const {
  const double s = elongation(d) - state_slot(d)[0];
  return 0.5 * k_ * s * s;
}

double MaxwellDamper::power(const Model&, double, const Data& d) const {
  const double F = k_ * (elongation(d) - state_slot(d)[0]);
  return -F * e_.dot(point_velocity(d, b_) - point_velocity(d, a_));
}

std::vector<ElementOutput> MaxwellDamper::outputs() const { return {{name_ + "_f", "N", "damper"}}; }

std::vector<ElementState> MaxwellDamper::states() const { return {{name_ + "_z", "m"}}; }

void MaxwellDamper::rest_states(const Model&, double, const Data& d, double* x) const { x[0] = elongation(d); }

}  // namespace hstdyn

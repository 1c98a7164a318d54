#pragma once
/// @file
/// The assembled model as the system of ordinary differential equations an Integrator
/// (solver/integrator.hpp) advances:
///   y = [q; v; x],   ẏ = f(t, y) = [v; M⁻¹ Q(q, v, x, t); ẋ(q, v, x, t)]      (model/dynamics.hpp)
/// q the active coordinates (m, rad), v their rates, x the elements' internal states. It says what
/// an integrator may use beyond f: the Jacobian where known, the times at which f changes abruptly,
/// the absolute tolerance of each component by its unit, and a partition of y by part and by time
/// scale, over which a multirate scheme can step fast and slow parts apart.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hstdyn/model/data.hpp"
#include "hstdyn/model/model.hpp"

namespace hstdyn {

class System {
 public:
  explicit System(std::shared_ptr<const Model> model);

  const Model& model() const { return *model_; }
  int size() const { return model_->state_size(); }

  /// ẏ = f(t, y), with d as scratch (one Data per thread). Allocates nothing.
  void rhs(double t, const double* y, double* ydot, Data& d) const;
  /// Whether jacobian() is available: no element gives its derivatives yet, so integrators that need
  /// ∂f/∂y form it by difference quotients (CVODE's dense direct solver does).
  bool has_jacobian() const { return false; }

  /// The times in (t0, t1] at which some element's force changes abruptly, increasing, each once;
  /// its restarts among them.
  std::vector<double> breakpoints(double t0, double t1) const;
  /// The times in (t0, t1] at which some element sets its states anew, increasing, each once: there
  /// the integrator stops, the state jumps (jump) and the integration starts afresh.
  std::vector<double> restarts(double t0, double t1) const;
  /// The elements' states in y = [q; v; x] set at restart time t.
  void jump(double t, double* y) const;

  /// Absolute tolerance of each component of y: `position` (m, rad) for coordinates and for states
  /// in m or rad, `velocity` (m/s, rad/s) for rates and the other states.
  Eigen::VectorXd absolute_tolerances(double position, double velocity) const;

  /// A contiguous slice of y that belongs to one part: a body's coordinates, their rates, or one
  /// element's internal states.
  struct Part {
    enum class Kind { coordinates, rates, states };
    std::string name;  ///< the body's or the element's
    Kind kind;
    int offset = 0, size = 0;
  };
  /// Every component of y in exactly one part, in the order of y.
  const std::vector<Part>& parts() const { return parts_; }

  /// The time scale of each body's coordinates (and of their rates) about the state q at t: the
  /// shortest of its coordinates' uncoupled periods 2π sqrt(M_ii / K_ii), K = −∂Q/∂q (s; infinite for
  /// a coordinate nothing holds: a rigid-body motion). An element's states get 0, unknown: their scale
  /// is the element's own (a Maxwell element's relaxation time), which elements do not declare yet.
  /// Indexed as parts().
  std::vector<double> time_scales(double t, const Eigen::VectorXd& q) const;

 private:
  std::shared_ptr<const Model> model_;
  std::vector<Part> parts_;
};

}  // namespace hstdyn

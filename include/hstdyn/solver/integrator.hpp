#pragma once
/// @file
/// An integrator of ẏ = f(t, y) from (t0, y0), stepped by its caller (sim/run.hpp): what CVODE's
/// (cvode_integrator.hpp) provides and any later one (a multirate scheme over the System's
/// partition, sim/system.hpp) must.

#include <stdexcept>
#include <string>

namespace hstdyn {

struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;         ///< by the integrator (not counting output evaluations)
  long jac_evals = 0;
  long lin_setups = 0;
  long err_test_fails = 0;
  long nonlin_iters = 0;
  long nonlin_conv_fails = 0;
  double last_step = 0;       ///< s
};

/// The integrator failed: when, with which CVODE flag, and on which state component.
class SolverError : public std::runtime_error {
 public:
  SolverError(const std::string& what, double t, std::string flag_name, int worst_component)
      : std::runtime_error(what), t_(t), flag_(std::move(flag_name)), worst_(worst_component) {}
  double time() const noexcept { return t_; }
  const std::string& flag_name() const noexcept { return flag_; }
  /// State component with the largest weighted local error estimate, −1 if unknown.
  int worst_component() const noexcept { return worst_; }

 private:
  double t_;
  std::string flag_;
  int worst_;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void set_max_step(double h) = 0;
  /// The next step ends exactly at t_stop (s), never beyond it.
  virtual void set_stop_time(double t_stop) = 0;
  /// Takes one internal step towards t_out and returns the time reached. Throws SolverError.
  virtual double step(double t_out) = 0;
  /// Solution (k = 0) or its k-th derivative at t within the last step.
  virtual void interpolate(double t, double* y, int k = 0) const = 0;
  /// Current time of the integrator, s.
  virtual double time() const = 0;
  virtual SolverStats stats() const = 0;
  virtual int size() const = 0;
  /// Starts afresh from (t, y), as from an initial value (a state that jumps: sim/system.hpp, jump);
  /// the statistics go on counting.
  virtual void restart(double t, const double* y) = 0;
};

}  // namespace hstdyn

#pragma once
/// @file
/// CVODE (SUNDIALS 6.4 to 7.x) behind an RAII wrapper. Every SUNDIALS object is owned here and freed
/// in the destructor; the right-hand side is called through an extern "C" trampoline that catches
/// every exception, stores it and returns −1, so no exception crosses into C. CVODE's own messages
/// are captured and put into the SolverError thrown afterwards.
///
/// Methods: Adams–Moulton with fixed-point iteration (no linear solver; the vehicle is not stiff at
/// the tolerances its accuracy needs), or BDF with Newton iteration and a dense direct solver.

#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "hstdyn/solver/integrator.hpp"

namespace hstdyn {

class CvodeIntegrator final : public Integrator {
 public:
  enum class Method { adams, bdf };
  /// ẏ = f(t, y); f must not allocate in the hot path. It may throw: the exception is rethrown
  /// from step().
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;

  /// @param atol  absolute tolerance per state component
  CvodeIntegrator(Method method, double rtol, const Eigen::VectorXd& atol, Rhs f, double t0,
                  const Eigen::VectorXd& y0);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void set_max_step(double h) override;
  /// The next step ends exactly at t_stop (s), never beyond it.
  void set_stop_time(double t_stop) override;
  /// Takes one internal step towards t_out and returns the time reached. Throws SolverError.
  double step(double t_out) override;
  /// Solution (k = 0) or its k-th derivative at t within the last step, by CVODE's interpolation.
  void interpolate(double t, double* y, int k = 0) const override;
  /// Current time of the integrator, s.
  double time() const override;
  SolverStats stats() const override;
  int size() const override { return n_; }
  /// CVodeReInit at (t, y): order 1 and a first step of CVODE's choosing.
  void restart(double t, const double* y) override;

 private:
  struct Handles;
  friend int cvode_rhs_trampoline(double t, void* y, void* ydot, void* user);
  [[noreturn]] void fail(int flag, const char* where);
  int n_;
  Rhs f_;
  std::exception_ptr pending_;
  std::string messages_;
  std::unique_ptr<Handles> h_;
  SolverStats before_;  ///< the counts before the last restart, which CVodeReInit clears
};

}  // namespace hstdyn

#pragma once
// The stepping of an integrator through a record's output samples, shared by a Run and
// Simulation::integrate: one internal step at a time, stopping exactly at the system's breakpoints,
// each output time k/rate taken from the integrator's interpolation within the last step, so that
// outputs never force a step. The stop flag and the step limit are checked before every step.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "hstdyn/sim/simulation.hpp"
#include "hstdyn/sim/system.hpp"
#include "hstdyn/solver/integrator.hpp"

namespace hstdyn::detail {

class Stepper {
 public:
  Stepper(const System& sys, Integrator& integ, double t_start, double t_end, const RunControl& control,
          std::uint64_t max_steps)
      : sys_(sys), integ_(integ), control_(control), t_start_(t_start), t_end_(t_end), t_(t_start), max_steps_(max_steps) {
    breaks_ = sys.breakpoints(t_start, t_end);
    breaks_.push_back(t_end);
    restarts_ = sys.restarts(t_start, t_end);
    restarts_.push_back(std::numeric_limits<double>::infinity());
    while (next_break_ < breaks_.size() && breaks_[next_break_] <= t_start) ++next_break_;
    integ_.set_stop_time(breaks_[next_break_]);
  }

  /// Calls emit(k, t_k) for k from `k` up to `target` (exclusive), t_k = k/rate, stepping as needed.
  template <class Emit>
  void advance(long& k, long target, double rate, Emit&& emit) {
    for (;;) {
      while (stepped_ && k < target) {
        const double tk = static_cast<double>(k) / rate;
        if (tk > t_) break;
        emit(k, tk);
        ++k;
      }
      if (k >= target) return;
      if (control_.stop != nullptr) {
        if (const int code = control_.stop->load(std::memory_order_relaxed)) throw RunStopped(t_, code);
      }
      if (restart_pending_) restart();
      if (++steps_ > max_steps_)
        throw SolverError("the run took more than limits.max_steps = " + std::to_string(max_steps_) +
                              " steps by t = " + std::to_string(t_) + " s",
                          t_, "limits.max_steps", -1);
      t_ = integ_.step(t_end_);
      stepped_ = true;
      // At a restart time the samples up to it come first, from the step that ended there.
      if (t_ >= restarts_[next_restart_]) {
        restart_pending_ = t_ == restarts_[next_restart_];
        while (restarts_[next_restart_] <= t_) ++next_restart_;
      }
      if (next_break_ < breaks_.size() && t_ >= breaks_[next_break_]) {
        while (next_break_ < breaks_.size() && breaks_[next_break_] <= t_) ++next_break_;
        if (next_break_ < breaks_.size()) integ_.set_stop_time(breaks_[next_break_]);
      }
      if (control_.progress && steps_ % 2000 == 0) control_.progress((t_ - t_start_) / (t_end_ - t_start_));
    }
  }

 private:
  // The state jumps at t_ (System::jump) and the integrator starts afresh from it.
  void restart() {
    restart_pending_ = false;
    y_.resize(static_cast<std::size_t>(integ_.size()));
    integ_.interpolate(t_, y_.data());
    sys_.jump(t_, y_.data());
    integ_.restart(t_, y_.data());
    if (next_break_ < breaks_.size()) integ_.set_stop_time(breaks_[next_break_]);
  }

  const System& sys_;
  Integrator& integ_;
  const RunControl& control_;
  double t_start_, t_end_, t_;
  std::uint64_t max_steps_, steps_ = 0;
  std::vector<double> breaks_, restarts_;
  std::size_t next_break_ = 0, next_restart_ = 0;
  bool restart_pending_ = false;
  std::vector<double> y_;
  bool stepped_ = false;
};

}  // namespace hstdyn::detail

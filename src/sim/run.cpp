#include "hstdyn/sim/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/solver/cvode_integrator.hpp"
#include "sim/stepper.hpp"

namespace hstdyn {

std::unique_ptr<Integrator> make_integrator(const System& sys, const SolverSettings& s, double t0,
                                            const Eigen::VectorXd& y0) {
  auto data = std::make_shared<Data>(make_data(sys.model()));
  auto f = [&sys, data](double t, const double* y, double* ydot) { sys.rhs(t, y, ydot, *data); };
  const auto method = s.method == "bdf" ? CvodeIntegrator::Method::bdf : CvodeIntegrator::Method::adams;
  auto integ = std::make_unique<CvodeIntegrator>(method, s.rtol, sys.absolute_tolerances(s.atol_position, s.atol_velocity),
                                                 f, t0, y0);
  integ->set_max_step(s.max_step);
  return integ;
}

namespace {

double seconds_since(double t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count() - t0;
}

}  // namespace

Run::Run(const Simulation& sim, SampleSink& sink, RunControl control)
    : sim_(sim), sink_(sink), control_(std::move(control)), system_(sim.model_ptr()), d_(make_data(sim.model())) {
  wall0_ = seconds_since(0);
  const Model& m = sim.model();
  y_ = Eigen::VectorXd::Zero(m.state_size());
  y_.head(m.nq) = sim.statics().q;
  y_.tail(m.nx) = sim.statics().x;
  t_last_ = sim.t_start();
  integ_ = make_integrator(system_, sim.scenario().solver, t_last_, y_);
  rate_ = sim.scenario().output.sample_rate;
  n_samples_ = std::max(1L, std::lround(sim.scenario().duration * rate_));
  t_end_ = static_cast<double>(n_samples_ - 1) / rate_;
  ydot_.resize(m.state_size());
  values_.resize(sim.channels().size());
  observers_ = make_run_observers(sim, n_samples_);
  for (const auto& make : control_.analyses) observers_.push_back(make(sim, n_samples_));
  // The floor points' frame, when something reads it.
  floor_frame_ = !m.floor_points.empty() &&
                 (std::any_of(observers_.begin(), observers_.end(), [](const auto& o) { return o->needs_floor_frame(); }) ||
                  std::any_of(sim.channels().begin(), sim.channels().end(),
                              [](const Channel& c) { return c.kind == Channel::Kind::floor; }));
  stepper_ = std::make_unique<detail::Stepper>(system_, *integ_, t_last_, t_end_, control_, sim.scenario().limits.max_steps);
  sink_.begin(sim.channels());
}

Run::~Run() = default;

void Run::emit(double t) {
  const Model& m = sim_.model();
  const int n = m.nq;
  integ_->interpolate(t, y_.data());
  system_.rhs(t, y_.data(), ydot_.data(), d_);
  const Vec3 f0 = floor_frame_ ? frame_specific_force(m, m.floor_points.front().body, t) : Vec3::Zero();
  const RunSample s{t, y_, ydot_, d_, f0};
  for (const auto& o : observers_) o->sample(s);
  const auto& channels = sim_.channels();
  const Eigen::VectorXd& q0 = sim_.statics().q;
  // A floor point's kinematics once for the axes of it that follow each other among the channels.
  int floor_point = -1;
  Vec3 floor_a = Vec3::Zero();
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const Channel& ch = channels[c];
    switch (ch.kind) {
      case Channel::Kind::displacement: values_[c] = y_[ch.index] - q0[ch.index]; break;
      case Channel::Kind::velocity: values_[c] = y_[n + ch.index]; break;
      case Channel::Kind::acceleration: values_[c] = ydot_[n + ch.index]; break;
      case Channel::Kind::output: values_[c] = d_.outputs[ch.index]; break;
      case Channel::Kind::floor:
        if (ch.index != floor_point) {
          floor_point = ch.index;
          floor_a = m.floor_accelerations(m.floor_points[static_cast<std::size_t>(ch.index)], y_.data(),
                                          ydot_.data() + n, f0);
        }
        values_[c] = floor_a[ch.axis];
        break;
    }
  }
  sink_.sample(t, values_);
  t_last_ = t;
}

void Run::advance_to(double t_target) {
  // Samples k/rate up to t_target, within the record.
  const long target =
      std::min(n_samples_, t_target < 0 ? 0L : static_cast<long>(std::floor(t_target * rate_ + 1e-9)) + 1);
  try {
    stepper_->advance(k_, target, rate_, [this](long, double t) { emit(t); });
  } catch (const SolverError& e) {
    throw explained(sim_.model(), e);
  }
}

RunResult Run::finish() {
  if (finished_) throw std::logic_error("Run::finish: called twice");
  advance_to(t_end_);
  finished_ = true;
  sink_.end();
  RunResult res;
  res.t_start = sim_.t_start();
  res.t_end = t_end_;
  res.samples = n_samples_;
  res.stats = integ_->stats();
  for (const auto& o : observers_) o->finish(res, n_samples_);
  double apart = 0;
  for (const auto& [key, seconds] : res.seconds_apart) apart += seconds;
  res.wall_seconds = seconds_since(wall0_) - apart;
  res.real_time_factor = (t_end_ - sim_.t_start()) / std::max(res.wall_seconds, 1e-12);
  return res;
}

SolverError explained(const Model& m, const SolverError& e) {
  std::string what = e.what();
  const int w = e.worst_component();
  if (w >= 0) {
    const bool vel = w >= m.nq;
    what += "; diverging: " + std::string(vel ? "velocity of " : "") + m.coord_name(w % m.nq);
  }
  what += ". Likely causes: a tolerance too loose or too tight for the excitation, a parameter "
          "out of its physical range (a stiffness or mass orders of magnitude off), or wheels "
          "hopping off a track with wavelengths shorter than a rigid track can carry";
  return SolverError(what, e.time(), e.flag_name(), w);
}

}  // namespace hstdyn

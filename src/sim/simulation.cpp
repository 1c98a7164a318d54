#include "hstdyn/sim/simulation.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "hstdyn/analysis/comfort.hpp"
#include "hstdyn/analysis/comfort_report.hpp"
#include "hstdyn/bearing/bearing_model.hpp"
#include "hstdyn/bearing/registry.hpp"
#include "hstdyn/forces/force_element.hpp"
#include "hstdyn/forces/spatial_wheel_rail.hpp"
#include "hstdyn/forces/wheel_rail_contact.hpp"
#include "hstdyn/core/input_error.hpp"
#include "hstdyn/model/data.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/track/spectrum.hpp"

namespace hstdyn {

namespace {

// Margin of profile kept beyond the wheels' reach at either end, m.
constexpr double kTrackMargin = 5.0;

// The layout a scenario's `curve.*` describes: straight without a radius.
track::Layout layout_of(const CurveSettings& c) {
  if (!(c.radius > 0)) return {};
  // Cant raises the outer rail: the right one in a curve to the left, a negative roll.
  const double kappa = (c.left ? 1.0 : -1.0) / c.radius;
  const double phi = (c.left ? -1.0 : 1.0) * track::cant_angle(c.cant_height);
  if (c.from_start) return track::Layout::constant_curve(kappa, phi);
  return track::Layout::curve({c.entry, c.transition, c.arc, c.transition, kappa, phi});
}


}  // namespace

Simulation::Simulation(const Scenario& sc, SimulationInputs inputs) : scenario_(sc), track_(std::move(inputs.track)) {
  try {
    build(inputs);
  } catch (const InputError& e) {
    // The engine knows the key at fault, the loader knew where it was given: name the line.
    throw located(sc, e);
  }
}

std::pair<double, double> Simulation::track_range(const Scenario& sc) {
  const auto [x_first, x_last] = track_contact_span(sc.vehicle);  // the leading and trailing wheels
  const double L = sc.track.runin_length;
  const double s_a = x_last - L;  // where the taper starts
  return {(L > 0 ? s_a - (x_first - x_last) : x_last) - kTrackMargin, x_first + sc.speed * sc.duration + kTrackMargin};
}

std::shared_ptr<const track::Track> Simulation::make_track(const Scenario& sc, double s_begin, double s_end,
                                                           const track::Irregularity* measured) {
  const track::Layout layout = layout_of(sc.curve);
  if (!sc.track.enabled) return std::make_shared<const track::Track>(layout);
  track::Irregularity irr;
  if (sc.track.spectrum == "measured") {
    if (measured == nullptr)
      throw std::invalid_argument("a measured track needs its irregularity read (io/simulation_inputs.hpp)");
    irr = *measured;
  } else {
    irr = track::generate(track::find_spectrum(sc.track.spectrum), sc.track.lambda_min, sc.track.lambda_max,
                          sc.track.seed, s_begin, s_end, sc.track.spacing);
  }
  const double L = sc.track.runin_length;
  const double x_last = track_contact_span(sc.vehicle).second;
  if (L > 0) track::apply_runin_taper(irr, x_last - L, L);
  return std::make_shared<const track::Track>(std::move(irr), layout);
}

void Simulation::build(const SimulationInputs& inputs) {
  const Scenario& sc = scenario_;
  t_start_ = run_interval(sc).first;
  std::tie(s_begin_, s_end_) = track_range(sc);
  if (!track_) track_ = make_track(sc, s_begin_, s_end_, inputs.measured_track.get());
  if (!track_->smooth()) {
    const auto& lv = track_->irregularity().left_vertical;
    if (lv.s0() > s_begin_ || lv.s_end() < s_end_) {
      const bool measured = sc.track.spectrum == "measured";
      // Named without a place: the constructor names the key's line in the scenario.
      throw InputError({}, 0, measured ? "track.file" : "track.spectrum",
                       std::string(measured ? "the measured profile" : "the track") + " covers " +
                           std::to_string(lv.s0()) + " to " + std::to_string(lv.s_end()) + " m, but this run needs " +
                           std::to_string(s_begin_) + " to " + std::to_string(s_end_) + " m");
    }
  }
  // The equilibrium with the reference bearing model first (the linear spring): it sizes the paper's
  // impulses (its F_r), and it is the start from which models that resolve their contacts (roller
  // bearings, with clearance) are solved.
  Scenario reference = sc;
  reference.bearing.model = reference_bearing_model();
  reference.bearing.per_bearing.assign(reference.bearing.per_bearing.size(), "");
  reference.fault.type = FaultType::none;
  const auto reference_model = build_model(reference, track_, nullptr, inputs.contact_table);
  if (track_->layout().straight()) {
    statics_ = solve_static(*reference_model, t_start_);
  } else {
    // Off straight track Newton's method may not reach the curve's state from the centred start (the
    // contacts' and creep laws' kinks stall it): it is continued there from the same vehicle's state
    // on the same rails laid straight.
    const auto straight = track_->smooth() ? std::make_shared<const track::Track>()
                                           : std::make_shared<const track::Track>(track_->irregularity(), track::Layout{});
    const auto straight_model = build_model(reference, straight, nullptr, reference_model->contact_table);
    statics_ = solve_static(*reference_model, t_start_, *straight_model, solve_static(*straight_model, t_start_).q);
  }
  model_ = build_model(sc, track_, &statics_.bearing_force, reference_model->contact_table);
  channels_ = resolve_channels(*model_, sc.output.channels);
  // The paper's impulses are an excitation, not part of the equilibrium; a roller bearing's contacts
  // are.
  bool contacts_change_statics = false;
  for (const BearingModel* bm : model_->bearing_models) contacts_change_statics |= bm->resolves_contacts();
  if (contacts_change_statics) statics_ = solve_static(*model_, t_start_, *reference_model, statics_.q);
}

std::unique_ptr<CvodeIntegrator> Simulation::make_integrator(const Eigen::VectorXd& y0) const {
  const int n = model_->nq;
  Eigen::VectorXd atol(model_->state_size());
  atol.head(n).setConstant(scenario_.solver.atol_position);
  atol.segment(n, n).setConstant(scenario_.solver.atol_velocity);
  for (const auto& e : model_->elements) {
    const auto states = e->states();
    for (std::size_t i = 0; i < states.size(); ++i)
      atol[2 * n + e->state_offset() + static_cast<int>(i)] =
          states[i].unit == "m" || states[i].unit == "rad" ? scenario_.solver.atol_position
                                                           : scenario_.solver.atol_velocity;
  }
  auto data = std::make_shared<Data>(make_data(*model_));
  const Model* m = model_.get();
  auto f = [m, data](double t, const double* y, double* ydot) { rhs(*m, t, y, ydot, *data); };
  const auto method = scenario_.solver.method == "bdf" ? CvodeIntegrator::Method::bdf
                                                       : CvodeIntegrator::Method::adams;
  auto integ = std::make_unique<CvodeIntegrator>(method, scenario_.solver.rtol, atol, f, t_start_, y0);
  integ->set_max_step(scenario_.solver.max_step);
  return integ;
}

namespace {

// Drives an integrator from its start to t_end: stops exactly at the models' breakpoints, and calls
// `emit` for each output time k/rate in [0, t_end] from CVODE's interpolation, so that outputs never
// force a step.
void drive(const Model& m, CvodeIntegrator& integ, double t_start, double t_end, long n_samples,
           double rate, const std::function<void(double, const Eigen::VectorXd&)>& emit,
           const RunControl& control, std::uint64_t max_steps) {
  std::vector<double> breaks;
  for (const BearingModel* bm : m.bearing_models)
    if (bm) bm->breakpoints(t_start, t_end, breaks);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  breaks.push_back(t_end);
  std::size_t next_break = 0;
  while (next_break < breaks.size() && breaks[next_break] <= t_start) ++next_break;
  integ.set_stop_time(breaks[next_break]);

  Eigen::VectorXd y(integ.size());
  long k = 0;
  double t = t_start;
  std::uint64_t steps = 0;
  while (k < n_samples) {
    if (control.stop != nullptr) {
      if (const int code = control.stop->load(std::memory_order_relaxed)) throw RunStopped(t, code);
    }
    if (++steps > max_steps)
      throw SolverError("the run took more than limits.max_steps = " + std::to_string(max_steps) +
                            " steps by t = " + std::to_string(t) + " s",
                        t, "limits.max_steps", -1);
    t = integ.step(t_end);
    while (k < n_samples) {
      const double tk = static_cast<double>(k) / rate;
      if (tk > t) break;
      integ.interpolate(tk, y.data());
      emit(tk, y);
      ++k;
    }
    if (next_break < breaks.size() && t >= breaks[next_break]) {
      while (next_break < breaks.size() && breaks[next_break] <= t) ++next_break;
      if (next_break < breaks.size()) integ.set_stop_time(breaks[next_break]);
    }
    if (control.progress && steps % 2000 == 0) control.progress((t - t_start) / (t_end - t_start));
  }
}

// drive(), with a solver failure reported in the model's terms: which coordinate was diverging and
// what usually causes it.
void drive_reporting(const Model& m, CvodeIntegrator& integ, double t_start, double t_end,
                     long n_samples, double rate,
                     const std::function<void(double, const Eigen::VectorXd&)>& emit,
                     const RunControl& control, std::uint64_t max_steps) {
  try {
    drive(m, integ, t_start, t_end, n_samples, rate, emit, control, max_steps);
  } catch (const SolverError& e) {
    std::string what = e.what();
    const int w = e.worst_component();
    if (w >= 0) {
      const bool vel = w >= m.nq;
      what += "; diverging: " + std::string(vel ? "velocity of " : "") + m.coord_name(w % m.nq);
    }
    what += ". Likely causes: a tolerance too loose or too tight for the excitation, a parameter "
            "out of its physical range (a stiffness or mass orders of magnitude off), or wheels "
            "hopping off a track with wavelengths shorter than a rigid track can carry";
    throw SolverError(what, e.time(), e.flag_name(), w);
  }
}

}  // namespace

SolverStats Simulation::integrate(const Eigen::VectorXd& y0, double t_end, double rate,
                                  const std::function<void(double, const Eigen::VectorXd&)>& observe,
                                  const RunControl& control) const {
  auto integ = make_integrator(y0);
  const long n = static_cast<long>(std::floor(t_end * rate + 1e-9)) + 1;
  drive_reporting(*model_, *integ, t_start_, t_end, n, rate, observe, control, scenario_.limits.max_steps);
  return integ->stats();
}

void Simulation::running_safety(const std::vector<const SpatialWheelRail*>& wheels,
                                const std::vector<std::vector<double>>& Y, const std::vector<std::vector<double>>& Q,
                                RunResult& res) const {
  if (wheels.empty()) return;
  const Model& m = *model_;
  const double rate = scenario_.output.sample_rate;
  // The steepest flange angle the tables hold, for Nadal's limit.
  const contact::ContactTable& table = *m.contact_table;
  for (std::size_t i = 0; i < table.lateral_nodes(); ++i)
    for (std::size_t j = 0; j < table.roll_nodes(); ++j) {
      const contact::TableContact c = table.node(contact::Side::left, i, j);
      if (c.flange.geometry.separate) res.flange_angle = std::max(res.flange_angle, c.flange.geometry.angle);
    }
  if (res.flange_angle > 0) res.nadal_limit = analysis::nadal_limit(res.flange_angle, scenario_.contact.friction);
  for (std::size_t w = 0; w < wheels.size(); ++w) {
    const double Q0 = statics_.wheel_load[w];
    res.wheel_safety.push_back({wheels[w]->name(), analysis::wheel_safety(Y[w], Q[w], Q0, rate, m.speed)});
  }
  // Wheelsets: a left and a right wheel on the same body.
  for (std::size_t a = 0; a < wheels.size(); ++a)
    for (std::size_t b = 0; b < wheels.size(); ++b)
      if (wheels[a]->wheelset() == wheels[b]->wheelset() && wheels[a]->side() == contact::Side::left &&
          wheels[b]->side() == contact::Side::right) {
        const double P0 = statics_.wheel_load[a] + statics_.wheel_load[b];
        res.wheelset_safety.push_back({m.bodies[static_cast<std::size_t>(wheels[a]->wheelset())].name,
                                       analysis::wheelset_safety(Y[a], Y[b], rate, m.speed),
                                       analysis::prudhomme_limit(P0)});
      }
}

RunResult Simulation::run(SampleSink& sink, const RunControl& control) const {
  const auto wall0 = std::chrono::steady_clock::now();
  const Model& m = *model_;
  const int n = m.nq;
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.state_size());
  y0.head(n) = statics_.q;
  y0.tail(m.nx) = statics_.x;
  auto integ = make_integrator(y0);

  const double rate = scenario_.output.sample_rate;
  const long n_samples = std::max(1L, std::lround(scenario_.duration * rate));
  const double t_end = static_cast<double>(n_samples - 1) / rate;

  RunResult res;
  res.t_start = t_start_;
  res.t_end = t_end;
  Data d = make_data(m);
  Eigen::VectorXd ydot(m.state_size());
  std::vector<double> values(channels_.size());
  std::vector<bool> in_contact(m.wheels.size(), true);
  res.contact_losses.per_wheel.assign(m.wheels.size(), 0);

  // The bogie frames' lateral accelerations, for the instability criterion.
  std::vector<std::pair<int, std::vector<double>>> bogie_ay;
  for (std::size_t b = 0; b < m.bodies.size(); ++b)
    if (m.bodies[b].kind == BodyKind::bogie && m.bodies[b].index[kY] >= 0) {
      bogie_ay.emplace_back(static_cast<int>(b), std::vector<double>());
      bogie_ay.back().second.reserve(static_cast<std::size_t>(n_samples));
    }

  // full3d's wheels: Y (outward) and Q, for the running safety.
  std::vector<const SpatialWheelRail*> spatial;
  for (const WheelRailContact* w : m.wheels)
    if (const auto* sw = dynamic_cast<const SpatialWheelRail*>(w)) spatial.push_back(sw);
  std::vector<std::vector<double>> wheel_y(spatial.size()), wheel_q(spatial.size());
  for (std::size_t w = 0; w < spatial.size(); ++w) {
    wheel_y[w].reserve(static_cast<std::size_t>(n_samples));
    wheel_q[w].reserve(static_cast<std::size_t>(n_samples));
  }

  // The floor points' accelerations, for ride comfort: x, y, z of each, along the axes the car body
  // moves (an empty record: an axis it does not).
  const bool comfort = scenario_.comfort.in_summary && !m.floor_points.empty() && analysis::comfort_possible(
                                                                                     rate, static_cast<std::size_t>(n_samples));
  const auto moves = [&](const Model::FloorPoint& p, int c) {
    return m.bodies[static_cast<std::size_t>(p.body)].index[c] >= 0;
  };
  std::vector<std::array<std::vector<double>, 3>> floor_a(comfort ? m.floor_points.size() : 0);
  for (std::size_t p = 0; p < floor_a.size(); ++p)
    for (int c = kX; c <= kZ; ++c)
      if (moves(m.floor_points[p], c)) floor_a[p][static_cast<std::size_t>(c)].reserve(static_cast<std::size_t>(n_samples));

  // The floor points' frame (the car body's), when something reads them.
  const bool floor_frame =
      !m.floor_points.empty() && (!floor_a.empty() || std::any_of(channels_.begin(), channels_.end(), [](const Channel& c) {
        return c.kind == Channel::Kind::floor;
      }));

  sink.begin(channels_);
  auto emit = [&](double t, const Eigen::VectorXd& y) {
    rhs(m, t, y.data(), ydot.data(), d);
    const Vec3 f0 = floor_frame ? frame_specific_force(m, m.floor_points.front().body, t) : Vec3::Zero();
    for (std::size_t p = 0; p < floor_a.size(); ++p)
      for (int c = kX; c <= kZ; ++c)
        if (moves(m.floor_points[p], c))
          floor_a[p][static_cast<std::size_t>(c)].push_back(
              m.floor_acceleration(m.floor_points[p], y.data(), ydot.data() + n, f0, c));
    for (auto& [b, a] : bogie_ay) a.push_back(ydot[n + m.bodies[static_cast<std::size_t>(b)].index[kY]]);
    bool outside = false;
    for (std::size_t w = 0; w < spatial.size(); ++w) {
      wheel_y[w].push_back(spatial[w]->outward_lateral(d));
      wheel_q[w].push_back(spatial[w]->load(d));
      outside = outside || spatial[w]->outside_tables(d);
    }
    if (outside) ++res.samples_outside_tables;
    for (std::size_t c = 0; c < channels_.size(); ++c) {
      const Channel& ch = channels_[c];
      switch (ch.kind) {
        case Channel::Kind::displacement: values[c] = y[ch.index] - statics_.q[ch.index]; break;
        case Channel::Kind::velocity: values[c] = y[n + ch.index]; break;
        case Channel::Kind::acceleration: values[c] = ydot[n + ch.index]; break;
        case Channel::Kind::output: values[c] = d.outputs[ch.index]; break;
        case Channel::Kind::floor:
          values[c] = m.floor_acceleration(m.floor_points[static_cast<std::size_t>(ch.index)], y.data(), ydot.data() + n,
                                           f0, ch.axis);
          break;
      }
    }
    for (std::size_t w = 0; w < m.wheels.size(); ++w) {
      const bool contact = m.wheels[w]->load(d) > 0;
      if (!contact) {
        ++res.contact_losses.samples;
        ++res.contact_losses.per_wheel[w];
        if (in_contact[w]) ++res.contact_losses.events;
      }
      in_contact[w] = contact;
    }
    sink.sample(t, values);
  };
  drive_reporting(m, *integ, t_start_, t_end, n_samples, rate, emit, control, scenario_.limits.max_steps);
  sink.end();

  res.samples = n_samples;
  res.stats = integ->stats();
  for (const auto& [b, a] : bogie_ay)
    res.instability.push_back({m.bodies[static_cast<std::size_t>(b)].name,
                               analysis::en14363_instability(a, rate, m.speed, m.bodies[static_cast<std::size_t>(b)].mass)});
  running_safety(spatial, wheel_y, wheel_q, res);
  res.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.real_time_factor = (t_end - t_start_) / std::max(res.wall_seconds, 1e-12);
  // Ride comfort from the recorded floor points: timed on its own (summary.json's timing.comfort_s).
  const auto comfort0 = std::chrono::steady_clock::now();
  if (comfort) {
    for (std::size_t p = 0; p < floor_a.size(); ++p) {
      const auto& fp = m.floor_points[p];
      analysis::ComfortSeries cs;
      const auto& rec = floor_a[p];
      cs.ax = rec[0];
      cs.ay = rec[1];
      cs.az = rec[2];
      cs.vertical = floor_channel(fp.name, kZ);
      cs.lateral = cs.ay.empty() ? "" : floor_channel(fp.name, kY);
      cs.longitudinal = cs.ax.empty() ? "" : floor_channel(fp.name, kX);
      cs.sample_rate = rate;
      cs.spectral_form = false;
      res.comfort.push_back({fp.name, fp.r, analysis::comfort_report(cs)});
    }
  } else if (!scenario_.comfort.in_summary) {
    res.comfort_note = "comfort.in_summary is false";
  } else if (m.floor_points.empty()) {
    res.comfort_note = "the vehicle has no car body";
  } else {
    res.comfort_note = "ride comfort needs at least one 5 s window sampled above 80 Hz: the record is " +
                       std::to_string(n_samples) + " samples at " + std::to_string(rate) + " Hz";
  }
  res.comfort_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - comfort0).count();
  return res;
}

}  // namespace hstdyn

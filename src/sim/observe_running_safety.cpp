#include <algorithm>
#include <cmath>
#include <optional>

#include "hstdyn/analysis/running_safety.hpp"
#include "hstdyn/analysis/safety_statistics.hpp"
#include "hstdyn/contact/contact_table.hpp"
#include "hstdyn/forces/spatial_wheel_rail.hpp"
#include "hstdyn/sim/run.hpp"
#include "sim/spatial_wheels.hpp"

namespace hstdyn::observers {

namespace {

// full3d's wheels: Y (outward) and Q of each fed to their accumulators as the run goes (bounded by the
// 2 m window and the percentiles' tails), judged at the end against the limits; and the car body's
// accelerations above the bogies, band-passed.
class RunningSafety final : public RunObserver {
 public:
  RunningSafety(const Simulation& sim, long samples) : sim_(sim), m_(sim.model()) {
    const auto n = static_cast<std::size_t>(std::max(samples, 0L));
    wheels_ = detail::spatial_wheels(m_);
    if (wheels_.empty()) return;
    const double rate = sim_.scenario().output.sample_rate;
    const std::vector<double>& load0 = sim_.statics().wheel_load;
    for (std::size_t w = 0; w < wheels_.size(); ++w) {
      wheel_.emplace_back(load0[w], rate, m_.speed, n);
      x_.push_back(m_.bodies[static_cast<std::size_t>(wheels_[w]->wheelset())].position.x());
    }
    const auto pairs = detail::wheelset_pairs(wheels_);
    for (const auto& [a, b] : pairs) wheelsets_.push_back({a, b, analysis::WheelsetSafetyAccumulator(rate, m_.speed, n)});
    // The wheels' forces low-passed once, for their own statistics and their wheelsets' unloading rates.
    forces_.emplace(wheels_.size(), pairs, rate, m_.speed, n);
    y_.resize(wheels_.size());
    q_.resize(wheels_.size());
    arc_.resize(wheels_.size());
    // EN 14363's ÿ*, z̈*: on the car body's floor above each bogie centre (its floor points but the
    // centre's), along the axes the car body moves.
    for (std::size_t p = 0; p < m_.floor_points.size(); ++p) {
      const Model::FloorPoint& fp = m_.floor_points[p];
      if (fp.name.ends_with("centre")) continue;
      const Body& body = m_.bodies[static_cast<std::size_t>(fp.body)];
      for (const int c : {kY, kZ})
        if (body.index[c] >= 0) body_.push_back({p, c});
    }
    // One bank of band passes for them all.
    if (!body_.empty()) band_.emplace(rate, n, body_.size());
    a_.resize(body_.size());
  }
  bool needs_floor_frame() const override { return !body_.empty(); }
  void sample(const RunSample& s) override {
    bool outside = false;
    for (std::size_t w = 0; w < wheels_.size(); ++w) {
      y_[w] = wheels_[w]->outward_lateral(s.data);
      q_[w] = wheels_[w]->load(s.data);
      wheel_[w].add(y_[w], q_[w]);
      arc_[w] = curved_ && on_arc(x_[w] + m_.speed * s.t);
      outside = outside || wheels_[w]->outside_tables(s.data);
    }
    if (forces_) forces_->add(y_.data(), q_.data(), arc_.data());
    for (Wheelset& ws : wheelsets_) ws.safety.add(y_[ws.left], y_[ws.right]);
    // A point's axes follow each other in body_: its kinematics once for them all.
    Vec3 a = Vec3::Zero();
    for (std::size_t k = 0; k < body_.size(); ++k) {
      const BodyAxis& b = body_[k];
      if (k == 0 || b.point != body_[k - 1].point)
        a = m_.floor_accelerations(m_.floor_points[b.point], s.y.data(), s.ydot.data() + m_.nq, s.floor_f0);
      a_[k] = a[b.axis];
    }
    if (band_) band_->add(a_.data());
    if (outside) ++outside_;
  }
  // running_safety, for full3d's wheels: each wheel's and wheelset's largest 2 m sliding means
  // against Nadal's and Prud'homme's limits, and the samples beyond the contact tables.
  void finish(RunResult& res, long /*samples*/) override {
    if (wheels_.empty()) return;
    // Nadal's angle: the wheel profile's flank, as the limit is defined (not the steepest contact
    // angle the tables reach, which a rolled wheelset's flange root can exceed).
    const double flange_angle = m_.contact_table->wheel_flank_angle();  // rad
    const double friction = sim_.scenario().contact.friction;
    const double nadal = flange_angle > 0 ? analysis::nadal_limit(flange_angle, friction) : 0;
    SummaryValue wheels = SummaryValue::array(), sets = SummaryValue::array();
    forces_->finish();
    for (std::size_t w = 0; w < wheels_.size(); ++w) {
      const analysis::WheelSafety s = wheel_[w].result();
      const analysis::WheelForces f = forces_->wheel(w);
      wheels.push(SummaryValue::object({{"wheel", wheels_[w]->name()},
                                        {"max_yq_2m", s.max_yq_2m},
                                        {"yq_2m_p99_85", finite_or_null(s.yq_2m_p9985)},
                                        {"yq_window_start_s", s.yq_at},
                                        {"max_unloading", s.max_unloading},
                                        {"unloading_at_s", s.unloading_at},
                                        {"q_20hz_p99_85_N", finite_or_null(f.q_p9985)},
                                        {"q_20hz_max_N", finite_or_null(f.q_max)},
                                        {"y_qst_N", finite_or_null(f.y_qst)},
                                        {"q_qst_N", finite_or_null(f.q_qst)},
                                        {"qst_values", static_cast<long>(f.arc_values)}}));
    }
    const std::vector<double>& load0 = sim_.statics().wheel_load;
    for (std::size_t k = 0; k < wheelsets_.size(); ++k) {
      const Wheelset& ws = wheelsets_[k];
      const analysis::WheelsetSafety s = ws.safety.result();
      const analysis::UnloadingRate u = forces_->wheelset(k);
      sets.push(SummaryValue::object(
          {{"wheelset", m_.bodies[static_cast<std::size_t>(wheels_[ws.left]->wheelset())].name},
           {"max_track_shift_force_2m_N", s.max_track_shift_2m},
           {"track_shift_force_2m_percentile_N", finite_or_null(s.track_shift_2m_percentile)},
           {"window_start_s", s.at},
           {"prudhomme_limit_N", analysis::prudhomme_limit(load0[ws.left] + load0[ws.right])},
           {"unloading_rate_20hz_max", u.max},
           {"unloading_rate_20hz_p99_85", finite_or_null(u.p9985)},
           {"unloading_rate_at_s", u.at},
           {"unloading_rate_limit", analysis::kUnloadingRateLimit},
           {"unloading_rate_limit_unverified", true}}));
    }
    SummaryValue body = SummaryValue::array();
    for (std::size_t k = 0; k < body_.size(); ++k) {
      const BodyAxis& b = body_[k];
      const analysis::BandAcceleration a = band_->result(k);
      body.push(SummaryValue::object({{"point", m_.floor_points[b.point].name},
                                      {"axis", b.axis == kY ? "y" : "z"},
                                      {"p0_15_m_s2", finite_or_null(a.p0015)},
                                      {"p99_85_m_s2", finite_or_null(a.p9985)},
                                      {"rms_m_s2", finite_or_null(a.rms)}}));
    }
    res.sections.push_back({"running_safety", SummaryValue::object({
        {"note", "Y/Q and track shift force as 2 m sliding means; docs/running-safety.md"},
        {"friction", friction},
        {"flange_angle_deg", flange_angle * 180 / 3.141592653589793},
        {"nadal_limit", nadal > 0 ? SummaryValue(nadal) : SummaryValue()},
        {"wheels", std::move(wheels)},
        {"wheelsets", std::move(sets)},
        {"carbody_accelerations", std::move(body)},
        {"filters", "Q, Y_qst, Q_qst and the unloading rate low-passed at 20 Hz, the car body's accelerations "
                    "band-passed to 0.4-10 Hz (Butterworth, order 4, causal); Y/Q and the track shift force "
                    "unfiltered"},
        {"unloading_rate_source", "GB/T 5599-2019 as secondary sources quote it: the standard's text was not "
                                  "checked; docs/running-safety.md"},
        {"limits_not_given", "EN 14363's limits of Q, Y_qst, Q_qst and the car body's accelerations: the "
                             "standard's text was not available to check them"},
        {"samples_outside_contact_tables", outside_}})});
  }

 private:
  struct Wheelset {
    std::size_t left, right;  // indices into wheels_
    analysis::WheelsetSafetyAccumulator safety;
  };
  struct BodyAxis {
    std::size_t point;  // into m_.floor_points
    int axis;           // kY or kZ
  };
  static SummaryValue finite_or_null(double v) { return std::isfinite(v) ? SummaryValue(v) : SummaryValue(); }
  // Whether track position s (m) lies on the curve's arc (all of it with steady curving).
  bool on_arc(double s) const {
    const CurveSettings& c = sim_.scenario().curve;
    if (!(c.radius > 0)) return false;
    return c.from_start || (s >= c.entry + c.transition && s <= c.entry + c.transition + c.arc);
  }
  const Simulation& sim_;
  const Model& m_;
  std::vector<const SpatialWheelRail*> wheels_;
  std::vector<analysis::WheelSafetyAccumulator> wheel_;
  std::optional<analysis::LowPassedWheelForces> forces_;  // every wheel's 20 Hz forces, once
  std::vector<double> x_;  // each wheel's nominal position along the track at t = 0, m
  std::vector<Wheelset> wheelsets_;
  std::vector<BodyAxis> body_;
  std::optional<analysis::BandAccelerationAccumulator> band_;  // body_'s accelerations, band-passed
  std::vector<double> a_;                                      // this sample's
  std::vector<double> y_, q_;  // this sample's outward lateral and vertical forces
  std::vector<char> arc_;      // and whether each wheel is on the arc
  bool curved_ = sim_.scenario().curve.radius > 0;
  long outside_ = 0;
};

}  // namespace

/// full3d's Y/Q, unloading and track shift force, and the samples outside the contact tables.
std::unique_ptr<RunObserver> running_safety(const Simulation& sim, long samples) {
  return std::make_unique<RunningSafety>(sim, samples);
}

}  // namespace hstdyn::observers

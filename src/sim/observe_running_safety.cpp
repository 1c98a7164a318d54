#include <algorithm>

#include "hstdyn/analysis/running_safety.hpp"
#include "hstdyn/contact/contact_table.hpp"
#include "hstdyn/forces/spatial_wheel_rail.hpp"
#include "sim/observers.hpp"

namespace hstdyn::observers {

namespace {

// full3d's wheels: Y (outward) and Q of each over the record, judged at the end against the limits.
class RunningSafety final : public RunObserver {
 public:
  RunningSafety(const Simulation& sim, long samples) : sim_(sim), m_(sim.model()) {
    for (const WheelRailContact* w : m_.wheels)
      if (const auto* sw = dynamic_cast<const SpatialWheelRail*>(w)) wheels_.push_back(sw);
    y_.resize(wheels_.size());
    q_.resize(wheels_.size());
    for (std::size_t w = 0; w < wheels_.size(); ++w) {
      y_[w].reserve(static_cast<std::size_t>(samples));
      q_[w].reserve(static_cast<std::size_t>(samples));
    }
  }
  void sample(const RunSample& s) override {
    bool outside = false;
    for (std::size_t w = 0; w < wheels_.size(); ++w) {
      y_[w].push_back(wheels_[w]->outward_lateral(s.data));
      q_[w].push_back(wheels_[w]->load(s.data));
      outside = outside || wheels_[w]->outside_tables(s.data);
    }
    if (outside) ++outside_;
  }
  void finish(RunResult& res, long /*samples*/) override {
    res.samples_outside_tables = outside_;
    if (wheels_.empty()) return;
    const double rate = sim_.scenario().output.sample_rate;
    // The steepest flange angle the tables hold, for Nadal's limit.
    const contact::ContactTable& table = *m_.contact_table;
    for (std::size_t i = 0; i < table.lateral_nodes(); ++i)
      for (std::size_t j = 0; j < table.roll_nodes(); ++j) {
        const contact::TableContact c = table.node(contact::Side::left, i, j);
        if (c.flange.geometry.separate) res.flange_angle = std::max(res.flange_angle, c.flange.geometry.angle);
      }
    if (res.flange_angle > 0) res.nadal_limit = analysis::nadal_limit(res.flange_angle, sim_.scenario().contact.friction);
    const std::vector<double>& load0 = sim_.statics().wheel_load;
    for (std::size_t w = 0; w < wheels_.size(); ++w)
      res.wheel_safety.push_back({wheels_[w]->name(), analysis::wheel_safety(y_[w], q_[w], load0[w], rate, m_.speed)});
    // Wheelsets: a left and a right wheel on the same body.
    for (std::size_t a = 0; a < wheels_.size(); ++a)
      for (std::size_t b = 0; b < wheels_.size(); ++b)
        if (wheels_[a]->wheelset() == wheels_[b]->wheelset() && wheels_[a]->side() == contact::Side::left &&
            wheels_[b]->side() == contact::Side::right) {
          const double P0 = load0[a] + load0[b];
          res.wheelset_safety.push_back({m_.bodies[static_cast<std::size_t>(wheels_[a]->wheelset())].name,
                                         analysis::wheelset_safety(y_[a], y_[b], rate, m_.speed),
                                         analysis::prudhomme_limit(P0)});
        }
  }

 private:
  const Simulation& sim_;
  const Model& m_;
  std::vector<const SpatialWheelRail*> wheels_;
  std::vector<std::vector<double>> y_, q_;
  long outside_ = 0;
};

}  // namespace

std::unique_ptr<RunObserver> running_safety(const Simulation& sim, long samples) {
  return std::make_unique<RunningSafety>(sim, samples);
}

}  // namespace hstdyn::observers

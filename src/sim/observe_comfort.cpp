#include <array>
#include <chrono>
#include <string>

#include "hstdyn/analysis/comfort.hpp"
#include "hstdyn/analysis/comfort_report.hpp"
#include "hstdyn/sim/channels.hpp"
#include "sim/observers.hpp"

namespace hstdyn::observers {

namespace {

// The floor points' accelerations, x, y, z of each along the axes the car body moves (an empty
// record: an axis it does not), reported at the end; or why there is no report.
class Comfort final : public RunObserver {
 public:
  Comfort(const Simulation& sim, long samples)
      : m_(sim.model()), rate_(sim.scenario().output.sample_rate) {
    const bool wanted = sim.scenario().comfort.in_summary;
    active_ = wanted && !m_.floor_points.empty() &&
              analysis::comfort_possible(rate_, static_cast<std::size_t>(samples));
    if (!wanted) {
      note_ = "comfort.in_summary is false";
    } else if (m_.floor_points.empty()) {
      note_ = "the vehicle has no car body";
    } else if (!active_) {
      note_ = "ride comfort needs at least one 5 s window sampled above 80 Hz: the record is " +
              std::to_string(samples) + " samples at " + std::to_string(rate_) + " Hz";
    }
    if (!active_) return;
    floor_a_.resize(m_.floor_points.size());
    for (std::size_t p = 0; p < floor_a_.size(); ++p)
      for (int c = kX; c <= kZ; ++c)
        if (moves(m_.floor_points[p], c)) floor_a_[p][static_cast<std::size_t>(c)].reserve(static_cast<std::size_t>(samples));
  }
  bool needs_floor_frame() const override { return active_; }
  void sample(const RunSample& s) override {
    const int n = m_.nq;
    for (std::size_t p = 0; p < floor_a_.size(); ++p)
      for (int c = kX; c <= kZ; ++c)
        if (moves(m_.floor_points[p], c))
          floor_a_[p][static_cast<std::size_t>(c)].push_back(
              m_.floor_acceleration(m_.floor_points[p], s.y.data(), s.ydot.data() + n, s.floor_f0, c));
  }
  void finish(RunResult& res, long /*samples*/) override {
    // Timed on its own (summary.json's timing.comfort_s).
    const auto comfort0 = std::chrono::steady_clock::now();
    res.comfort_note = note_;
    for (std::size_t p = 0; p < floor_a_.size(); ++p) {
      const auto& fp = m_.floor_points[p];
      analysis::ComfortSeries cs;
      const auto& rec = floor_a_[p];
      cs.ax = rec[0];
      cs.ay = rec[1];
      cs.az = rec[2];
      cs.vertical = floor_channel(fp.name, kZ);
      cs.lateral = cs.ay.empty() ? "" : floor_channel(fp.name, kY);
      cs.longitudinal = cs.ax.empty() ? "" : floor_channel(fp.name, kX);
      cs.sample_rate = rate_;
      cs.spectral_form = false;
      res.comfort.push_back({fp.name, fp.r, analysis::comfort_report(cs)});
    }
    res.comfort_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - comfort0).count();
  }

 private:
  bool moves(const Model::FloorPoint& p, int c) const { return m_.bodies[static_cast<std::size_t>(p.body)].index[c] >= 0; }
  const Model& m_;
  double rate_;
  bool active_ = false;
  std::string note_;
  std::vector<std::array<std::vector<double>, 3>> floor_a_;
};

}  // namespace

std::unique_ptr<RunObserver> comfort(const Simulation& sim, long samples) { return std::make_unique<Comfort>(sim, samples); }

}  // namespace hstdyn::observers

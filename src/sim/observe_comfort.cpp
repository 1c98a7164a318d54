#include <chrono>
#include <string>

#include "hstdyn/analysis/comfort.hpp"
#include "hstdyn/analysis/comfort_report.hpp"
#include "hstdyn/sim/channels.hpp"
#include "hstdyn/sim/run.hpp"

namespace hstdyn::observers {

namespace {

// The floor points' accelerations, x, y, z of each along the axes the car body moves, fed to each
// point's report as the run goes (a 5 s window in memory, not the record), reported at the end; or
// why there is no report.
class Comfort final : public RunObserver {
 public:
  Comfort(const Simulation& sim, long samples)
      : m_(sim.model()), rate_(sim.scenario().output.sample_rate), floor_height_(sim.scenario().comfort.floor_height) {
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
    for (const auto& fp : m_.floor_points) {
      analysis::ComfortAxes axes;
      axes.vertical = floor_channel(fp.name, kZ);
      axes.has_lateral = moves(fp, kY);
      axes.has_longitudinal = moves(fp, kX);
      axes.lateral = axes.has_lateral ? floor_channel(fp.name, kY) : "";
      axes.longitudinal = axes.has_longitudinal ? floor_channel(fp.name, kX) : "";
      axes.sample_rate = rate_;
      axes.spectral_form = false;
      points_.emplace_back(std::move(axes));
    }
  }
  bool needs_floor_frame() const override { return active_; }
  void sample(const RunSample& s) override {
    if (!active_) return;
    // Timed with finish (summary.json's timing.comfort_s).
    const auto t0 = std::chrono::steady_clock::now();
    const int n = m_.nq;
    for (std::size_t p = 0; p < points_.size(); ++p) {
      const auto& fp = m_.floor_points[p];
      const Vec3 f = m_.floor_accelerations(fp, s.y.data(), s.ydot.data() + n, s.floor_f0);
      const auto a = [&](int c) { return moves(fp, c) ? f[c] : 0.0; };
      points_[p].add(a(kZ), a(kY), a(kX));
    }
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // comfort: each floor point's report, or why there is none; its time apart (timing.comfort_s).
  void finish(RunResult& res, long /*samples*/) override {
    const auto t0 = std::chrono::steady_clock::now();
    SummaryValue cf = SummaryValue::object(
        {{"note", "ride comfort at the car body's floor points (docs/comfort.md): accelerations in the car body's "
                  "track frame, as the floor_<point>_a* channels"},
         {"floor_height_m", floor_height_}});
    if (points_.empty()) {
      cf.set("points", nullptr);
      cf.set("why_not", note_);
    } else {
      SummaryValue points = SummaryValue::array();
      for (std::size_t p = 0; p < points_.size(); ++p) {
        const auto& fp = m_.floor_points[p];
        points.push(SummaryValue::object({{"point", fp.name},
                                          {"position_m", SummaryValue::array({fp.r.x(), fp.r.y(), fp.r.z()})},
                                          {"report", analysis::comfort_report_summary(points_[p].finish())}}));
      }
      cf.set("points", std::move(points));
    }
    res.sections.push_back({"comfort", std::move(cf)});
    res.seconds_apart.emplace_back("comfort_s",
                                   seconds_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }

 private:
  bool moves(const Model::FloorPoint& p, int c) const { return m_.bodies[static_cast<std::size_t>(p.body)].index[c] >= 0; }
  const Model& m_;
  double rate_;
  double floor_height_;  // m
  bool active_ = false;
  std::string note_;
  std::vector<analysis::ComfortAccumulator> points_;
  double seconds_ = 0;
};

}  // namespace

/// Ride comfort at the car body's floor points (timed apart: timing.comfort_s).
std::unique_ptr<RunObserver> comfort(const Simulation& sim, long samples) { return std::make_unique<Comfort>(sim, samples); }

}  // namespace hstdyn::observers

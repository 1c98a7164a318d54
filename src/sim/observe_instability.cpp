#include "hstdyn/analysis/instability.hpp"
#include "sim/observers.hpp"

namespace hstdyn::observers {

namespace {

// The bogie frames' lateral accelerations over the record, filtered and judged at the end.
class Instability final : public RunObserver {
 public:
  Instability(const Simulation& sim, long samples) : m_(sim.model()), rate_(sim.scenario().output.sample_rate) {
    for (std::size_t b = 0; b < m_.bodies.size(); ++b)
      if (m_.bodies[b].kind == BodyKind::bogie && m_.bodies[b].index[kY] >= 0) {
        bogie_ay_.emplace_back(static_cast<int>(b), std::vector<double>());
        bogie_ay_.back().second.reserve(static_cast<std::size_t>(samples));
      }
  }
  void sample(const RunSample& s) override {
    for (auto& [b, a] : bogie_ay_) a.push_back(s.ydot[m_.nq + m_.bodies[static_cast<std::size_t>(b)].index[kY]]);
  }
  void finish(RunResult& r, long /*samples*/) override {
    for (const auto& [b, a] : bogie_ay_) {
      const Body& body = m_.bodies[static_cast<std::size_t>(b)];
      r.instability.push_back({body.name, analysis::en14363_instability(a, rate_, m_.speed, body.mass)});
    }
  }

 private:
  const Model& m_;
  double rate_;
  std::vector<std::pair<int, std::vector<double>>> bogie_ay_;
};

}  // namespace

std::unique_ptr<RunObserver> instability(const Simulation& sim, long samples) {
  return std::make_unique<Instability>(sim, samples);
}

}  // namespace hstdyn::observers

#include <algorithm>
#include <vector>

#include "hstdyn/forces/wheel_rail_contact.hpp"
#include "hstdyn/sim/run.hpp"

namespace hstdyn::observers {

namespace {

// A wheel is out of contact at a sample where its normal load is not positive; an event is a
// sample out of contact after one in contact (every wheel is in contact before the first).
class LossCounter final : public RunObserver {
 public:
  explicit LossCounter(const Simulation& sim)
      : m_(sim.model()), in_contact_(m_.wheels.size(), 1), per_wheel_(m_.wheels.size(), 0) {}
  void sample(const RunSample& s) override {
    for (std::size_t w = 0; w < m_.wheels.size(); ++w) {
      const bool contact = m_.wheels[w]->load(s.data) > 0;
      if (!contact) {
        ++samples_;
        ++per_wheel_[w];
        if (in_contact_[w] != 0) ++events_;
      }
      in_contact_[w] = contact;
    }
  }
  // contact_losses: events, wheel-samples without contact and their share of all, per wheel.
  void finish(RunResult& r, long samples) override {
    const long wheel_samples = std::max(1L, samples * static_cast<long>(m_.wheels.size()));
    r.sections.push_back({"contact_losses", SummaryValue::object({
        {"events", events_},
        {"samples", samples_},
        {"fraction", static_cast<double>(samples_) / static_cast<double>(wheel_samples)},
        {"per_wheel_samples", SummaryValue::array(per_wheel_)},
        {"note", "counted at the output samples of the recorded interval"}})});
  }

 private:
  const Model& m_;
  std::vector<char> in_contact_;  // bytes, not vector<bool>'s bits: one load and store a wheel
  std::vector<long> per_wheel_;  // samples without contact
  long events_ = 0, samples_ = 0;
};

}  // namespace

/// Wheels' losses of contact at the output samples.
std::unique_ptr<RunObserver> contact_losses(const Simulation& sim, long /*samples*/) {
  return std::make_unique<LossCounter>(sim);
}

}  // namespace hstdyn::observers

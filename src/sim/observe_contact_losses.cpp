#include "hstdyn/forces/wheel_rail_contact.hpp"
#include "sim/observers.hpp"

namespace hstdyn::observers {

namespace {

// A wheel is out of contact at a sample where its normal load is not positive; an event is a
// sample out of contact after one in contact (every wheel is in contact before the first).
class LossCounter final : public RunObserver {
 public:
  explicit LossCounter(const Simulation& sim) : m_(sim.model()), in_contact_(m_.wheels.size(), true) {
    losses_.per_wheel.assign(m_.wheels.size(), 0);
  }
  void sample(const RunSample& s) override {
    for (std::size_t w = 0; w < m_.wheels.size(); ++w) {
      const bool contact = m_.wheels[w]->load(s.data) > 0;
      if (!contact) {
        ++losses_.samples;
        ++losses_.per_wheel[w];
        if (in_contact_[w]) ++losses_.events;
      }
      in_contact_[w] = contact;
    }
  }
  void finish(RunResult& r, long /*samples*/) override { r.contact_losses = losses_; }

 private:
  const Model& m_;
  std::vector<bool> in_contact_;
  hstdyn::ContactLosses losses_;
};

}  // namespace

std::unique_ptr<RunObserver> contact_losses(const Simulation& sim, long /*samples*/) {
  return std::make_unique<LossCounter>(sim);
}

}  // namespace hstdyn::observers

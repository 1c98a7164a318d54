#include "hstdyn/sim/run.hpp"
#include "sim/observers.hpp"

namespace hstdyn {

std::vector<std::unique_ptr<RunObserver>> make_run_observers(const Simulation& sim, long samples) {
  std::vector<std::unique_ptr<RunObserver>> v;
  v.push_back(observers::contact_losses(sim, samples));
  v.push_back(observers::instability(sim, samples));
  v.push_back(observers::running_safety(sim, samples));
  v.push_back(observers::comfort(sim, samples));
  return v;
}

}  // namespace hstdyn

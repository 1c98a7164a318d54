#pragma once
// The analyses a run keeps (sim/run.hpp), one file each: what each records per sample and what it
// writes into the RunResult.

#include <memory>

#include "hstdyn/sim/run.hpp"

namespace hstdyn::observers {

/// Wheels' losses of contact at the output samples.
std::unique_ptr<RunObserver> contact_losses(const Simulation& sim, long samples);
/// EN 14363's instability criterion on each bogie frame that moves laterally.
std::unique_ptr<RunObserver> instability(const Simulation& sim, long samples);
/// full3d's Y/Q, unloading and track shift force, and the samples outside the contact tables.
std::unique_ptr<RunObserver> running_safety(const Simulation& sim, long samples);
/// Ride comfort at the car body's floor points (timed apart: RunResult::comfort_seconds).
std::unique_ptr<RunObserver> comfort(const Simulation& sim, long samples);

}  // namespace hstdyn::observers

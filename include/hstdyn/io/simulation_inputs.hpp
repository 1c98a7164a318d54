#pragma once
/// @file
/// What a Simulation reads from files (sim/simulation.hpp: the engine reads none), loaded and
/// checked here: a measured track's irregularity, full3d's profile pairs and contact tables.

#include <memory>

#include "hstdyn/core/scenario.hpp"
#include "hstdyn/sim/simulation.hpp"

namespace hstdyn {

/// The inputs of a Simulation of `scenario` on `track` (null: its own, generated or measured).
/// Contact tables are shared between scenarios of the same contact setup (io/contact_io.hpp).
/// @throws InputError for a file that cannot be read or holds a bad profile, at its file and line.
SimulationInputs load_inputs(const Scenario& scenario, std::shared_ptr<const track::Track> track = nullptr);

/// The irregularity of a measured track (`track.spectrum: measured`), read; null for any other.
std::shared_ptr<const track::Irregularity> measured_irregularity(const Scenario& scenario);

/// The Simulation of `scenario` on its loaded inputs, its output checked (check_output).
/// @throws InputError, at the line of the key at fault.
Simulation make_simulation(const Scenario& scenario, std::shared_ptr<const track::Track> track = nullptr);

/// Refuses a run whose time series would take more than limits.max_output_gb, or whose .npy header
/// would exceed what numpy.load reads by default (io/npy.hpp). @throws InputError at the key.
void check_output(const Simulation& sim);

}  // namespace hstdyn

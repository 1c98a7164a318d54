#pragma once
// The resolved scenario as JSON, converted from its own YAML dump so that the two never disagree:
// summary.json's parameters, a sweep's typed parameters and its runs' identities.

#include <nlohmann/json.hpp>

#include "hstdyn/core/scenario.hpp"

namespace hstdyn::io_detail {

/// Every key of dump_scenario_yaml, in its order; integers exact (seeds up to 2^64 − 1), quoted
/// scalars as strings.
nlohmann::ordered_json scenario_json(const Scenario& scenario);

/// canonical_json and run_id (hstdyn/io/sweep.hpp) from the scenario's scenario_json, which a
/// sweep has made already for the run's parameters.
std::string canonical_json(const Scenario& scenario, const nlohmann::ordered_json& resolved);
std::string run_id(const Scenario& scenario, const nlohmann::ordered_json& resolved);

}  // namespace hstdyn::io_detail

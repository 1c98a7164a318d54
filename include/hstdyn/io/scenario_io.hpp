#pragma once
/// @file
/// Reading scenarios and vehicle files (YAML) into plain structs in SI units, and writing a fully
/// resolved scenario back. `docs/scenario.md` and `docs/vehicle-data.md` describe the formats.
/// Every problem with the input is reported as an InputError naming the file, line and dotted key.
/// Bearing model names are checked against the registry (`bearing_model_names()` in
/// `hstdyn/bearing/registry.hpp`), the one list of them.

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "hstdyn/core/input_error.hpp"
#include "hstdyn/core/scenario.hpp"
#include "hstdyn/model/vehicle_params.hpp"

namespace hstdyn {

/// Reads a scenario file, then applies command-line overrides, each `KEY=VALUE` with a dotted key
/// (`track.seed=7`, `vehicle.carbody.mass_kg=30000`, `output.channels=[a, b]`). A VALUE is read as
/// YAML and checked exactly like the file's value; errors about it name `<command line>`.
/// Paths in the file are relative to the file's directory, paths given on the command line to the
/// current directory.
Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& sets = {});

/// As load_scenario, from text; `pretend_file` is named in errors and anchors relative paths (empty:
/// the current directory).
Scenario load_scenario_from_string(std::string_view yaml, const std::filesystem::path& pretend_file,
                                   const std::vector<std::string>& sets = {});

/// Reads a vehicle file (every parameter `{value, source}`), in SI units.
VehicleParams load_vehicle(const std::filesystem::path& file);

/// The fully resolved scenario as YAML: every key, every vehicle parameter as a bare number in the
/// unit its key states, absolute paths. Loading it gives back the same Scenario (except `source`).
std::string dump_scenario_yaml(const Scenario& scenario);

/// One section of that dump (`track`, `contact`, ...; not `vehicle`, whose parameters come from its
/// own table) as `key: value` lines of every key the key table has in it: what a cache of results
/// that depend on the section keys on, so that a key added to the table is part of the key.
/// @throws std::invalid_argument for `vehicle` or a section the table does not have.
std::string dump_section_yaml(const Scenario& scenario, std::string_view section);

/// The error of a check across several keys, named at the one the user changed: of `keys` (the
/// check's keys, in its order), the first given on the command line (given last: it overrides the
/// files), else the first a file gives, else the first at the line of its section, or at the scenario
/// file when none is given (every key a default). Every check across keys names its key through it.
InputError cross_key_error(const Scenario& scenario, std::initializer_list<std::string_view> keys,
                           const std::string& what);

/// The scenario's keys as a Markdown table (key, unit, default, allowed): docs/scenario.md's.
std::string scenario_keys_markdown();

/// Lowest accepted output.sample_rate_hz: kSampleRatePerBpfi × BPFI, so that the highest bearing
/// line is resolved with margin above Nyquist.
inline constexpr double kSampleRatePerBpfi = 2.5;
double min_sample_rate(const VehicleParams& vehicle, double speed_m_s);

}  // namespace hstdyn

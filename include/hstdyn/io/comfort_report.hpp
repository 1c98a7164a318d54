#pragma once
/// @file
/// The ride comfort report of one point of the car body (analysis/comfort_report.hpp) as JSON:
/// notes, sperling, sperling_spectral_form (if asked for), en12299. `hstdyn comfort` writes it for a
/// time series' columns; every run's summary.json for the car body's floor points.

#include <string>

#include "hstdyn/analysis/comfort_report.hpp"

namespace hstdyn {

using analysis::ComfortOverflow;
using analysis::ComfortSeries;

/// The report as a JSON object, the standards and forms named beside their values.
std::string comfort_report_json(const analysis::ComfortReport& report);

/// comfort_report_json of analysis::comfort_report(s).
/// @throws std::invalid_argument for a sample rate not above 80 Hz or fewer samples than one 5 s window;
///         ComfortOverflow when a measure is not finite (every number of a report is).
std::string comfort_report_json(const ComfortSeries& s);

}  // namespace hstdyn

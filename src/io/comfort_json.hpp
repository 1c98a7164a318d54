#pragma once
// A comfort report as JSON, for the text of io/comfort_report.hpp and for summary.json to insert
// without reading that text back.

#include <nlohmann/json.hpp>

#include "hstdyn/analysis/comfort_report.hpp"

namespace hstdyn::io_detail {

nlohmann::ordered_json comfort_json(const analysis::ComfortReport& report);

}  // namespace hstdyn::io_detail

#pragma once
// Shared by the time-series readers: the sample rate from a uniform time column.

#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hstdyn/core/input_error.hpp"
#include "hstdyn/io/timeseries_file.hpp"
#include "hstdyn/util/shortest_number.hpp"
#include "core/utf8.hpp"

namespace hstdyn::detail {

/// The first names of a list, for an error that says what was expected; shown (escaped and cut
/// short), as they come from the file.
inline std::string name_list(const std::vector<std::string>& names) {
  constexpr std::size_t kShown = 12;
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < kShown; ++i)
    out += (i ? ", " : "") + shown(names[i]);
  if (names.size() > kShown) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return names.empty() ? "(no channel)" : out;
}

/// Sets ts.sample_rate; `where(i)` names sample i for an error (a line, or a row).
template <class Table, class Where>
void set_uniform_rate(Table& ts, const std::filesystem::path& file, Where where) {
  if (ts.time.size() < 16) throw InputError(file, 0, "", "fewer than 16 samples");
  const double dt = (ts.time.back() - ts.time.front()) / static_cast<double>(ts.time.size() - 1);
  if (!(dt > 0)) {
    // Named at the first sample that is not later than the one before it.
    std::size_t i = 1;
    while (i + 1 < ts.time.size() && ts.time[i] > ts.time[i - 1]) ++i;
    const auto [line, what] = where(i);
    throw InputError(file, line, "time_s", what + "the time column does not increase");
  }
  // A span beyond the range of a double, or a step so small that its inverse is, has no sample rate.
  if (!std::isfinite(dt) || !std::isfinite(1.0 / dt)) {
    throw InputError(file, 0, "time_s", "the time column's mean step, " + shortest(dt) +
                                            " s, gives no finite sample rate");
  }
  for (std::size_t i = 1; i < ts.time.size(); ++i)
    if (!(std::abs(ts.time[i] - ts.time[i - 1] - dt) <= 1e-6 * dt)) {
      const auto [line, what] = where(i);
      throw InputError(file, line, "time_s", what + "the sampling is not uniform");
    }
  ts.sample_rate = 1.0 / dt;
}

}  // namespace hstdyn::detail

#include "hstdyn/io/measured_track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "hstdyn/core/input_error.hpp"
#include "hstdyn/util/shortest_number.hpp"
#include "io/csv_reader.hpp"
#include "io/input_file.hpp"

namespace hstdyn::track {

namespace {

std::string num(double x) { return shortest(x); }

constexpr std::uintmax_t max_csv_bytes = 64ull << 20;
constexpr double max_abs_distance = kMeasuredMaxDistance;
constexpr double min_spacing = kMeasuredMinSpacing;
constexpr double max_abs_irregularity = kMeasuredMaxIrregularity;
constexpr std::string_view header3 = "distance_m,left_vertical_m,right_vertical_m";
constexpr std::string_view header5 = csv_header;

}  // namespace

Irregularity read_measured_csv(const std::filesystem::path& file) {
  const auto fail = [&file](int line, const std::string& what) -> InputError {
    return InputError(file, line, "", what);
  };
  io_detail::InputFile in(file, max_csv_bytes, "cannot read the measured profile");
  io_detail::CsvReader csv(in);
  if (csv.header().empty()) throw fail(0, "measured profile is empty (no header)");
  std::string header;
  for (const std::string& h : csv.header()) header += (header.empty() ? "" : ",") + h;
  const std::size_t columns = header == header3 ? 3 : header == header5 ? 5 : 0;
  if (columns == 0)
    throw fail(csv.header_line(), "header must be '" + std::string(header3) + "' optionally followed by "
                                  "',left_lateral_m,right_lateral_m'");

  std::vector<std::vector<double>> cols(5);
  std::vector<int> row_line;
  std::vector<double> row;
  while (csv.next(row, columns, true)) {
    const int line_no = csv.line();
    if (!(std::abs(row[0]) <= max_abs_distance))
      throw fail(line_no, "distance_m " + num(row[0]) + " m is beyond the +-" + num(max_abs_distance) + " m accepted");
    for (std::size_t col = 1; col < columns; ++col)
      if (!(std::abs(row[col]) <= max_abs_irregularity))
        throw fail(line_no, "column " + std::to_string(col + 1) + ": " + num(row[col]) + " m is beyond the +-" +
                                num(max_abs_irregularity) + " m accepted for an irregularity (are "
                                "the values in metres?)");
    for (std::size_t col = 0; col < columns; ++col) cols[col].push_back(row[col]);
    row_line.push_back(line_no);
  }
  const int line_no = csv.line();
  const std::vector<double>& s = cols[0];
  const std::size_t n = s.size();
  if (n < 2) throw fail(line_no, "measured profile needs at least 2 rows");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(s[i] > s[i - 1])) throw fail(row_line[i], "distance_m must increase strictly");
  }
  const double ds = (s[n - 1] - s[0]) / static_cast<double>(n - 1);
  if (!(ds >= min_spacing)) {
    throw fail(row_line[1], "distance_m is spaced by " + num(ds) + " m on average; at least " +
                                num(min_spacing) + " m is accepted");
  }
  for (std::size_t i = 1; i < n; ++i) {
    // 1e-9 of the step, plus the rounding of the distances themselves.
    const double tol = 1e-9 * ds + 4.0 * std::numeric_limits<double>::epsilon() *
                                       std::max(std::abs(s[i]), std::abs(s[i - 1]));
    if (std::abs((s[i] - s[i - 1]) - ds) > tol) {
      throw fail(row_line[i], "distance_m is not uniformly spaced: step " + num(s[i] - s[i - 1]) +
                                  " m, mean step " + num(ds) + " m");
    }
  }
  Irregularity irr;
  irr.left_vertical = Profile(s[0], ds, cols[1]);
  irr.right_vertical = Profile(s[0], ds, cols[2]);
  if (columns == 5) {
    irr.left_lateral = Profile(s[0], ds, cols[3]);
    irr.right_lateral = Profile(s[0], ds, cols[4]);
  } else {
    irr.left_lateral = Profile(s[0], ds, std::vector<double>(n, 0.0));
    irr.right_lateral = Profile(s[0], ds, std::vector<double>(n, 0.0));
  }
  return irr;
}

}  // namespace hstdyn::track

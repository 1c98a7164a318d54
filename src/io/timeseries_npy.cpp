#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "hstdyn/io/input_error.hpp"
#include "hstdyn/io/npy.hpp"
#include "hstdyn/io/timeseries_file.hpp"
#include "timeseries_uniform.hpp"

namespace hstdyn {

TimeSeries read_timeseries_npy(const std::filesystem::path& file, const std::string& channel) {
  const NpyTable t = read_npy_preamble(file);
  const auto find = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(t.fields.begin(), t.fields.end(), name) - t.fields.begin());
  };
  const std::size_t time_col = find("time_s"), col = find(channel);
  if (time_col == t.fields.size()) throw InputError(file, 0, "", "no time_s field in the .npy array");
  if (col == t.fields.size() || channel == "time_s")
    throw InputError(file, 0, channel, "no such channel among the .npy array's fields");

  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(t.data_offset));
  const std::size_t nf = t.fields.size();
  std::vector<double> row(nf);
  TimeSeries ts;
  ts.time.reserve(t.rows);
  ts.values.reserve(t.rows);
  for (std::uint64_t r = 0; r < t.rows; ++r) {
    if (!in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(nf * sizeof(double))))
      throw InputError(file, 0, "", "cannot read row " + std::to_string(r));
    for (std::size_t c : {time_col, col})
      if (!std::isfinite(row[c]))
        throw InputError(file, 0, t.fields[c], "row " + std::to_string(r) + ": expected a finite number");
    ts.time.push_back(row[time_col]);
    ts.values.push_back(row[col]);
  }
  detail::set_uniform_rate(ts, file, [](std::size_t i) {
    return std::pair<int, std::string>(0, "row " + std::to_string(i) + ": ");
  });
  return ts;
}

}  // namespace hstdyn

// Fuzz target: the measured rail profile reader (track.spectrum: measured, track.file). An input is
// refused with an InputError or read; the profiles read must evaluate to finite heights and slopes
// along their whole length, as the wheel-rail contact evaluates them.

#include <cmath>
#include <cstdint>

#include "fuzz_input.hpp"
#include "hstdyn/core/input_error.hpp"
#include "hstdyn/io/measured_track.hpp"
#include "hstdyn/track/irregularity.hpp"

using hstdyn::fuzz::finding;

namespace {

void check(const hstdyn::track::Profile& p, std::size_t rows) {
  if (p.size() != rows || rows < 2) finding("a profile does not have one sample per row");
  if (!std::isfinite(p.s0()) || !(p.spacing() > 0) || !std::isfinite(p.spacing()) || !std::isfinite(p.s_end()))
    finding("a profile's grid is not finite");
  const double s[] = {p.s0(), p.s_end(), 0.5 * (p.s0() + p.s_end()), p.s0() + 0.5 * p.spacing(),
                      p.s0() - p.spacing(), p.s_end() + p.spacing()};
  for (double x : s)
    if (!std::isfinite(p(x)) || !std::isfinite(p.slope(x))) finding("a profile evaluates to a non-finite value");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static hstdyn::fuzz::InputPath input(".csv");
  const std::filesystem::path& file = input.write(data, size);
  hstdyn::track::Irregularity irr;
  try {
    irr = hstdyn::track::read_measured_csv(file);
  } catch (const hstdyn::InputError&) {
    return 0;
  }
  const std::size_t rows = irr.left_vertical.size();
  check(irr.left_vertical, rows);
  check(irr.right_vertical, rows);
  check(irr.left_lateral, rows);
  check(irr.right_lateral, rows);
  return 0;
}

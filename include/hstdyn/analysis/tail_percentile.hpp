#pragma once
/// @file
/// A percentile of a series fed one value at a time, exactly, in memory of its tail only: for the
/// p-th percentile (0 < p < 1) of n values with the linear interpolation between order statistics
/// (x₍ⱼ₎ sorted ascending, h = p (n − 1), P = x₍⌊h⌋₎ + (h − ⌊h⌋)(x₍⌊h⌋+1₎ − x₍⌊h⌋₎), as NumPy's default
/// and EN 14363's 99.85 % of a quantity's sliding means), only the n − ⌊p(n − 1)⌋ largest values (for
/// p ≥ ½; the smallest ones below) can be x₍⌊h⌋₎ or x₍⌊h⌋+1₎. Given the most values it will see, it
/// keeps that many: 0.15 % of them for EN 14363's percentiles, whatever the run's length. Fed fewer, it
/// is exact for what it was fed; fed more, a logic error.

#include <cstddef>
#include <functional>
#include <queue>
#include <vector>

namespace hstdyn::analysis {

class TailPercentile {
 public:
  /// @param p        the percentile as a fraction, in (0, 1)
  /// @param at_most  the most values add() will see
  TailPercentile(double p, std::size_t at_most);
  void add(double x) {
    if (n_ == at_most_) too_many();
    ++n_;
    const double v = upper_ ? x : -x;
    // Most values lie inside the tail's bound: one comparison, inline.
    if (kept_.size() < capacity_ || v > kept_.top()) keep(v);
  }
  std::size_t count() const { return n_; }
  /// The percentile of the values fed; NaN for none.
  double value() const;

 private:
  static std::size_t tail(double p, std::size_t n);
  [[noreturn]] static void too_many();
  void keep(double v);
  double p_;
  bool upper_;
  std::size_t capacity_, at_most_, n_ = 0;
  // The kept tail, its least extreme value on top: a min-heap of the largest (upper) or a max-heap of
  // the smallest, as values of the sign that makes it a min-heap.
  std::priority_queue<double, std::vector<double>, std::greater<>> kept_;
};

}  // namespace hstdyn::analysis

#include "hstdyn/analysis/tail_percentile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hstdyn::analysis {

std::size_t TailPercentile::tail(double p, std::size_t n) {
  if (n == 0) return 0;
  // The ascending ranks ⌊h⌋ and ⌊h⌋ + 1, h = p (n − 1), counted from the kept end.
  const auto lo = static_cast<std::size_t>(std::floor(p * static_cast<double>(n - 1)));
  return std::min(n, p >= 0.5 ? n - lo : lo + 2);
}

TailPercentile::TailPercentile(double p, std::size_t at_most)
    : p_(p), upper_(p >= 0.5), capacity_(tail(p, at_most)), at_most_(at_most) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("TailPercentile: p must lie in (0, 1)");
}

void TailPercentile::too_many() { throw std::logic_error("TailPercentile: more values than it was told of"); }

// v belongs to the tail: taken in while there is room, else in place of the least extreme kept.
void TailPercentile::keep(double v) {
  if (kept_.size() >= capacity_) kept_.pop();
  kept_.push(v);
}

double TailPercentile::value() const {
  if (n_ == 0) return std::numeric_limits<double>::quiet_NaN();
  // The tail, most extreme first: e[0] the largest (upper) or the smallest (lower) of all.
  auto heap = kept_;
  std::vector<double> e;
  while (!heap.empty()) e.push_back(upper_ ? heap.top() : -heap.top()), heap.pop();
  std::reverse(e.begin(), e.end());
  // x₍ᵣ₎, ascending rank r, from the tail: as the whole sorted series has it, the same operations.
  const auto at = [&](std::size_t r) { return upper_ ? e[n_ - 1 - r] : e[r]; };
  const double h = p_ * static_cast<double>(n_ - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const double a = at(lo);
  const double b = lo + 1 < n_ ? at(lo + 1) : a;
  return a + (h - static_cast<double>(lo)) * (b - a);
}

}  // namespace hstdyn::analysis

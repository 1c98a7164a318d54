#include "hstdyn/analysis/comfort_report.hpp"

#include <algorithm>
#include <cmath>

#include "hstdyn/util/shortest_number.hpp"

namespace hstdyn::analysis {

namespace {

// Refuses an axis whose measure came out infinite or NaN, naming its channel and its largest value.
void require_finite(std::span<const double> values, std::span<const double> record, const std::string& channel,
                    const char* measure) {
  if (std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) return;
  double peak = 0;
  for (double a : record) peak = std::max(peak, std::abs(a));
  throw ComfortOverflow(channel, std::string(measure) + " of " + channel + " overflows a double: its accelerations "
                                     "reach " + shortest(peak) + " m/s^2; expected a car body's (of the order of 1 m/s^2)");
}

}  // namespace

ComfortReport comfort_report(const ComfortSeries& s) {
  const double fs = s.sample_rate;
  const std::size_t n = s.az.size();
  check_comfort_record(fs, n);
  const std::size_t window = comfort_window_samples(fs);
  const bool lateral = !s.ay.empty(), longitudinal = !s.ax.empty();
  if ((lateral && s.ay.size() != n) || (longitudinal && s.ax.size() != n))
    throw std::invalid_argument("the axes' records differ in length");
  const double t0 = s.t0;
  const std::size_t windows = n / window;
  ComfortReport r;
  r.t0 = t0;
  r.window_samples = window;
  r.windows = windows;
  r.vertical = s.vertical;
  if (lateral) r.lateral = s.lateral;
  if (longitudinal) r.longitudinal = s.longitudinal;
  // An axis not measured is named by its channel, when the caller has one for it.
  const auto missing = [](const std::string& name, const char* axis) {
    return name.empty() ? std::string("no ") + axis + " acceleration" : name + " is not in the series";
  };
  if (!lateral)
    r.notes.push_back(missing(s.lateral, "lateral") + " (a vertical-plane run has no lateral motion): no lateral "
                      "Sperling index and no y term in N_MV");
  if (!longitudinal) r.notes.push_back(missing(s.longitudinal, "longitudinal") + ": no x term in N_MV");
  if (windows * window < n)
    r.notes.push_back("the last " + shortest(static_cast<double>(n - windows * window) / fs) +
                      " s do not fill a 5 s window and are not used");

  const auto sperling = [&](SperlingForm form) {
    const auto index = [&](std::span<const double> a, SperlingDirection d, const std::string& channel) {
      SperlingIndex w = sperling_index(a, fs, d, form);
      require_finite(w.w, a, channel, "Sperling's index");
      return ComfortReport::SperlingAxis{channel, std::move(w)};
    };
    ComfortReport::Sperling o{index(s.az, SperlingDirection::vertical, s.vertical), std::nullopt};
    if (lateral) o.lateral = index(s.ay, SperlingDirection::lateral, s.lateral);
    return o;
  };
  r.sperling = sperling(SperlingForm::per_band);
  if (s.spectral_form) r.sperling_spectral = sperling(SperlingForm::spectral);

  // An axis not measured (an empty record) has no values.
  const auto rms = [&](std::span<const double> a, En12299Weighting w) -> std::optional<std::vector<double>> {
    if (a.empty()) return std::nullopt;
    return window_rms(en12299_weighted(a, fs, w), window);
  };
  auto rz = rms(s.az, En12299Weighting::wb), ry = rms(s.ay, En12299Weighting::wd), rx = rms(s.ax, En12299Weighting::wd);
  require_finite(*rz, s.az, s.vertical, "EN 12299's r.m.s.");
  if (ry) require_finite(*ry, s.ay, s.lateral, "EN 12299's r.m.s.");
  if (rx) require_finite(*rx, s.ax, s.longitudinal, "EN 12299's r.m.s.");
  for (std::size_t i = 0; i < windows; ++i) r.rms_5s.start_s.push_back(t0 + static_cast<double>(i * window) / fs);
  const auto span_of = [](const std::optional<std::vector<double>>& v) {
    return v ? std::span<const double>(*v) : std::span<const double>();
  };
  r.blocks = en12299_mean_comfort(span_of(rx), span_of(ry), *rz);
  double n_mv = 0;
  for (const MeanComfortBlock& b : r.blocks) {
    if (!std::isfinite(b.n_mv)) {  // finite p95s whose squares overflow: the largest axis's
      const double largest = std::max({b.az_p95, rx ? b.ax_p95 : 0.0, ry ? b.ay_p95 : 0.0});
      const bool z = largest == b.az_p95, y = !z && ry && largest == b.ay_p95;
      require_finite(std::span(&b.n_mv, 1), z ? s.az : y ? s.ay : s.ax, z ? s.vertical : y ? s.lateral : s.longitudinal,
                     "EN 12299's N_MV");
    }
    n_mv = std::max(n_mv, b.n_mv);
  }
  if (!r.blocks.empty()) r.n_mv = n_mv;
  r.rms_5s.z = std::move(*rz);
  r.rms_5s.y = std::move(ry);
  r.rms_5s.x = std::move(rx);
  return r;
}

}  // namespace hstdyn::analysis

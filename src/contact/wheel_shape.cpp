#include "hstdyn/contact/wheel_shape.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "hstdyn/track/irregularity.hpp"

namespace hstdyn::contact {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMm = 1000.0;          // mm per m
constexpr double kDeg = 180.0 / kPi;    // deg per rad

// θ − centre wrapped to (−π, π].
double wrapped(double theta, double centre) {
  const double d = std::remainder(theta - centre, 2 * kPi);
  return d == -kPi ? kPi : d;
}

constexpr std::pair<WheelDefectKind, const char*> kKinds[] = {
    {WheelDefectKind::eccentricity, "eccentricity"}, {WheelDefectKind::polygon, "polygon"}, {WheelDefectKind::flat, "flat"}};
constexpr std::pair<FlatShape, const char*> kShapes[] = {{FlatShape::fresh, "fresh"}, {FlatShape::rounded, "rounded"}};

}  // namespace

double fresh_flat_depth(double length, double radius) {
  const double h = 0.5 * length;
  // R − √(R² − h²) without the cancellation of two near numbers: h²/(R + √(R² − h²)).
  return h * h / (radius + std::sqrt((radius - h) * (radius + h)));
}

double rounded_flat_max_depth(double length, double radius) {
  const double s = std::sin(length / (4 * radius));
  return 2 * radius * s * s;
}

WheelShape::WheelShape(const std::vector<WheelDefectSettings>& defects, double radius) : radius_(radius) {
  if (!(radius > 0)) throw std::invalid_argument("WheelShape: the radius must be positive");
  for (const WheelDefectSettings& d : defects) {
    switch (d.kind) {
      case WheelDefectKind::eccentricity:
        harmonics_.push_back({1, d.amplitude, d.phase});
        break;
      case WheelDefectKind::polygon:
        if (d.order < 1) throw std::invalid_argument("WheelShape: a polygon's order is at least 1");
        harmonics_.push_back({d.order, d.amplitude, d.phase});
        break;
      case WheelDefectKind::flat:
        if (d.shape == FlatShape::fresh) {
          if (!(d.length > 0 && d.length < 2 * radius))
            throw std::invalid_argument("WheelShape: a fresh flat's chord lies between 0 and the diameter");
          flats_.push_back({true, d.phase, std::asin(d.length / (2 * radius)), fresh_flat_depth(d.length, radius)});
        } else {
          if (!(d.length > 0 && d.length < 2 * kPi * radius && d.depth > 0 &&
                d.depth <= rounded_flat_max_depth(d.length, radius)))
            throw std::invalid_argument(
                "WheelShape: a rounded flat is shorter than the circumference, and no deeper than its arc's chord");
          flats_.push_back({false, d.phase, d.length / (2 * radius), d.depth});
        }
        break;
    }
  }
}

WheelShape::Deviation WheelShape::at(double theta) const {
  Deviation out;
  if (roughness_) {
    // The arc length of the rotation within its revolution, [0, 2πR).
    double turn = std::fmod(theta, 2 * kPi);
    if (turn < 0) turn += 2 * kPi;
    const double u = radius_ * turn;
    out.w += (*roughness_)(u);
    out.dw += radius_ * roughness_->slope(u);
  }
  for (const Harmonic& h : harmonics_) {
    const double a = h.order * theta - h.phase;
    out.w += h.amplitude * std::cos(a);
    out.dw -= h.amplitude * h.order * std::sin(a);
  }
  for (const Flat& f : flats_) {
    const double d = wrapped(theta, f.centre);
    const double ad = std::abs(d);
    if (!(ad < f.half_angle)) continue;
    const double sign = d < 0 ? -1.0 : 1.0;
    if (f.fresh) {
      // The chord's nearer end, α₀ − |Δ| from the bottom: w = −R (1 − cos u), dw/dΔ = R sin u · sgn Δ.
      const double u = f.half_angle - ad;
      const double s = std::sin(0.5 * u);
      out.w -= 2 * radius_ * s * s;  // R (1 − cos u) without cancellation
      out.dw += radius_ * std::sin(u) * sign;
    } else {
      // The raised cosine over |Δ| < L/2R: 2π x/L = π Δ/half_angle.
      const double k = kPi / f.half_angle;
      out.w -= 0.5 * f.depth * (1 + std::cos(k * d));
      out.dw += 0.5 * f.depth * k * std::sin(k * d);
    }
  }
  return out;
}

WheelShape::Deviation WheelShape::at(double theta, double s) const {
  const double weight = track::runin_weight(s, fade_start_, fade_length_);
  if (weight == 0) return {};
  Deviation d = at(theta);
  d.w *= weight, d.dw *= weight;
  return d;
}

void WheelShape::flat_edges(double t0, double t1, double spin, std::vector<double>& out) const {
  if (flats_.empty() || !(spin > 0)) return;
  constexpr double kTurn = 2 * std::numbers::pi;
  for (const Flat& f : flats_)
    for (const double edge : {f.centre - f.half_angle, f.centre + f.half_angle})
      // Ω t = edge + 2π k for the integers k that fall in (t0, t1].
      for (double k = std::floor((spin * t0 - edge) / kTurn);; ++k) {
        const double t = (edge + kTurn * k) / spin;
        if (t > t1) break;
        if (t > t0) out.push_back(t);
      }
}

bool wheel_defect_key_applies(const WheelDefectSettings& d, std::string_view sub) {
  const bool flat = d.kind == WheelDefectKind::flat;
  if (sub == "order") return d.kind == WheelDefectKind::polygon;
  if (sub == "amplitude_mm") return !flat;
  if (sub == "length_mm" || sub == "shape") return flat;
  if (sub == "depth_mm") return flat && d.shape == FlatShape::rounded;
  return true;
}

std::vector<WheelDefectSettings> defects_of_wheel(const std::vector<WheelDefectSettings>& all, int wheel) {
  std::vector<WheelDefectSettings> out;
  for (const WheelDefectSettings& d : all)
    if (d.wheel == wheel) out.push_back(d);
  return out;
}

const ParameterTable<WheelDefectSettings>& wheel_defect_parameters() {
  using W = WheelDefectSettings;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static const ParameterTable<W> t =
      ParameterTable<W>()
          .choice("kind", kKinds, &W::kind,
                  "required in every item; a polygon is one harmonic of the radius, an eccentricity its first")
          .integer("wheel", 1, 8, &W::wheel,
                   "the wheel that carries it: 2k − 1 the left, 2k the right wheel of wheelset k (the vehicle must have it)")
          .integer("order", 1, 100000, &W::order,
                   "`polygon`: n, harmonics per revolution (high-speed wheels show 18 to 24); its line "
                   "n V/(π D) must lie below the record's Nyquist frequency")
          .real("amplitude_mm", "mm", kMm, {0, 5, true, false}, &W::amplitude,
                "`polygon`: A of the radius deviation A cos(nθ − phase), half its peak to peak; `eccentricity`: "
                "the offset e of the wheel's centre")
          .real("phase_deg", "deg", kDeg, {-360, 360}, &W::phase,
                "`polygon`, `eccentricity`: the harmonic's phase (the largest radius touches at θ = phase/n); "
                "`flat`: the angle θ at which its centre touches; θ is the wheel's rotation since the record's start")
          .real("length_mm", "mm", kMm, {0, kInf, true, false}, &W::length,
                "`flat`: its length (fresh: the chord, below the diameter; rounded: along the circumference, "
                "below it); required for a flat")
          .choice("shape", kShapes, &W::shape,
                  "`flat`: `fresh`, a chord cut into the tread (its depth follows from the length), or `rounded`, "
                  "worn to a raised cosine of `depth_mm`")
          .real("depth_mm", "mm", kMm, {0, 10, true, false}, &W::depth,
                "`rounded` flat: its depth, at most the sagitta of the chord across its arc, 2R sin²(L/4R) (the "
                "rail bridges a deeper one); required for one");
  return t;
}

}  // namespace hstdyn::contact

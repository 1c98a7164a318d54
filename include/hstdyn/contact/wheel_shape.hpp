#pragma once
/// @file
/// An out-of-round wheel (docs/wheels.md): its radius deviation w(θ) (m; positive, a larger radius)
/// against its own rotation angle θ (rad), the sum of its defects (core/scenario.hpp,
/// WheelDefectSettings) on a wheel of nominal radius R:
///   polygon of order n:  w = A cos(nθ − φ);  eccentricity e: n = 1, A = e (to first order in e/R);
///   fresh flat, a chord of length L centred at θ_f: with Δ = θ − θ_f wrapped to (−π, π] and
///       α₀ = asin(L/2R),  w = −R (1 − cos(α₀ − |Δ|)) for |Δ| < α₀:
///       the chord's lowest point, its nearer end (the wheel pivots on the flat's edges), so that the
///       depth at Δ = 0 is R (1 − cos α₀) = R − √(R² − L²/4) ≈ L²/8R;
///   rounded flat of length L and depth d along the circumference, x = R Δ:
///       w = −(d/2)(1 + cos(2π x/L)) for |x| < L/2.
/// A contact sees the deviation as its wheel's lowest point lowered by w: the compression grows by w
/// (forces/vertical_wheel_rail.hpp, forces/spatial_wheel_rail.hpp). Where the wheel's rotation is a
/// coordinate (full3d's spin perturbation β), the force's moment about the axle is −P dw/dθ, the
/// gradient of the contact's energy in β, so that the deviation does work only through the rolling.
/// A wheel's short-wave roughness (track/roughness.hpp) adds to w as one more periodic deviation.

#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "hstdyn/core/parameters.hpp"
#include "hstdyn/core/scenario.hpp"
#include "hstdyn/track/profile.hpp"

namespace hstdyn::contact {

class WheelShape {
 public:
  /// A round wheel.
  WheelShape() = default;
  /// The wheel carrying `defects` (all of them its own), of nominal radius `radius` (m).
  /// Throws std::invalid_argument for what the scenario's checks refuse (a flat longer than the wheel
  /// allows, a polygon of order 0).
  WheelShape(const std::vector<WheelDefectSettings>& defects, double radius);

  bool round() const { return harmonics_.empty() && flats_.empty() && !roughness_; }

  /// Adds the wheel's short-wave roughness (track/roughness.hpp, wheel_roughness): its radius
  /// deviation against the arc length R θ over one revolution.
  void add_roughness(track::Profile roughness) {
    roughness_ = std::make_shared<const track::Profile>(std::move(roughness));
  }

  struct Deviation {
    double w = 0;   ///< radius deviation, m
    double dw = 0;  ///< dw/dθ, m/rad
  };
  /// w(θ) and its slope at rotation angle θ (rad, any value).
  Deviation at(double theta) const;

  /// The deviation fades in over the run-in as the rails' irregularity does, by the weight
  /// track::runin_weight(s, s_start, length) at the wheel's track position s.
  void fade_in(double s_start, double length) { fade_start_ = s_start, fade_length_ = length; }
  /// w(θ) and dw/dθ weighted by the run-in at track position s.
  Deviation at(double theta, double s) const;

  /// Appends the times in (t0, t1] (s) at which a flat's edges reach the contact, the wheel turning at
  /// θ = Ω t (Ω = `spin`, rad/s): a flat passes in L/V, which a step of the smooth running before it
  /// would step across (the contacts' breakpoints).
  void flat_edges(double t0, double t1, double spin, std::vector<double>& out) const;

 private:
  struct Harmonic {
    int order;
    double amplitude, phase;
  };
  struct Flat {
    bool fresh;
    double centre;      ///< θ_f, rad
    double half_angle;  ///< α₀ (fresh) or L/2R (rounded), rad
    double depth;       ///< rounded: d, m
  };
  std::vector<Harmonic> harmonics_;
  std::vector<Flat> flats_;
  std::shared_ptr<const track::Profile> roughness_;
  double radius_ = 0;
  double fade_start_ = -std::numeric_limits<double>::infinity(), fade_length_ = 0;
};

/// The depth of a fresh flat of chord `length` on a wheel of radius `radius`: R − √(R² − L²/4), m.
double fresh_flat_depth(double length, double radius);

/// The deepest a rounded flat of arc length `length` can be and still be reached by a straight rail:
/// the sagitta of the chord across that arc, R (1 − cos(L/2R)) = 2R sin²(L/4R) ≈ L²/8R, m.
double rounded_flat_max_depth(double length, double radius);

/// Whether the key `sub` of an item of `wheel_defects:` belongs to a defect like `d` (`order` to a
/// polygon, `amplitude_mm` to a polygon or an eccentricity, `length_mm` and `shape` to a flat,
/// `depth_mm` to a rounded one; `kind`, `wheel` and `phase_deg` to all): the reader refuses the others,
/// the dump writes only these.
bool wheel_defect_key_applies(const WheelDefectSettings& d, std::string_view sub);

/// The defects among `all` that wheel `wheel` (1-based) carries.
std::vector<WheelDefectSettings> defects_of_wheel(const std::vector<WheelDefectSettings>& all, int wheel);

/// The keys of an item of `wheel_defects:` (docs/wheels.md, docs/scenario.md).
const ParameterTable<WheelDefectSettings>& wheel_defect_parameters();

}  // namespace hstdyn::contact

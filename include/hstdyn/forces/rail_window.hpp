#pragma once
/// @file
/// A flexible rail under a group of wheels (docs/flexible-track.md): a span of Timoshenko rail
/// (track/rail_beam.hpp) on discrete supports, fixed to the ground, that travels with the wheels it
/// carries. Each support (a rail seat, spaced d) is a chain
///   rail node w_s —pad k_p, c_p— seat mass m₁ (z₁) —bed k_b, c_b— bed mass m₂ (z₂) —subgrade k_g, c_g— ground,
///   m₁ z̈₁ = F_p − F_b,   m₂ z̈₂ = F_b − k_g z₂ − c_g ż₂ − S_j + S_{j−1},
///   F_p = k_p (w_s − z₁) + c_p (ẇ_s − ż₁),   F_b = k_b (z₁ − z₂) + c_b (ż₁ − ż₂),
/// with S_j = k_w (z₂,j − z₂,j+1) + c_w (ż₂,j − ż₂,j+1) the shear between neighbouring bed masses
/// (Zhai's ballast blocks),
/// and the rail, nodes spaced h = d/n_e, with its element matrices assembled into M and K:
///   M ü + β K u̇ + K u = −Σ_seats e_s F_p − Σ_wheels N(x_c) P,   β = η/(2π f_pp),
/// with P the wheel's normal load (N, down on the rail) at its track position x_c = V t + x₀ and N the
/// element's shape functions there; displacements are up (m) from the track loaded by its own
/// weight. The span holds n_b bays, each from a seat's x − d/2 to x + d/2; its ends are free and lie
/// `window_beyond_m` or more beyond the outermost wheels, where a wheel's deflection has decayed to
/// about 10⁻⁴ of its value. When the wheels have advanced one seat spacing, the rearmost bay's storage
/// becomes the front bay (a relabelling: the other states stay where they are), set at rest: the
/// integrator restarts there (restarts(), jump_states()). A wheel's contact reads the rail under it
/// (at()): N·u, and the local compliance of its point, which the contact puts in series with Hertz,
/// so that the load's point is as compliant as the exact beam's and the mesh adds no line at V/h.

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include "hstdyn/core/scenario.hpp"
#include "hstdyn/forces/force_element.hpp"
#include "hstdyn/track/rail_beam.hpp"
#include "hstdyn/util/band_cholesky.hpp"

namespace hstdyn {

class WheelRailContact;

class RailWindow final : public ForceElement {
 public:
  /// A rail (`name`: "rail_left_1") under wheels whose track positions at t = 0 lie in
  /// [x_rear, x_front] (m), the wheels moving at `speed` (m/s).
  RailWindow(std::string name, const TrackStructureSettings& s, double speed, double x_rear, double x_front);

  /// A wheel this rail carries, at track position V t + x0 (m); its load is read from the contact
  /// (WheelRailContact::load), which the model evaluates before the rail.
  void add_contact(const WheelRailContact* contact, double x0);

  /// The rail under track position s (m) at time t: its displacement N·u (m, up) and the local
  /// compliance of the point (m/N).
  struct Point {
    double w = 0, compliance = 0;
  };
  Point at(double t, double s, const Data& d) const;

  void add_forces(const Model& m, double t, Data& d) const override;
  /// The rail's strain energy ½ uᵀK u and the supports' springs', J.
  double potential_energy(const Model& m, double t, const Data& d) const override;
  /// ½ u̇ᵀM u̇ and the support masses', J.
  double kinetic_energy(const Model& m, double t, const Data& d) const override;
  /// It acts on no body: the wheels' contacts carry its force to them.
  double power(const Model&, double, const Data&) const override { return 0; }
  std::string name() const override { return name_; }
  std::vector<ElementState> states() const override;
  int state_count() const override { return 2 * ndof_ + 4 * bays_; }
  /// The track at rest under the wheels' loads at d's displacements: the contacts' static loads
  /// solved with the rail's static flexibility, then the rail and the supports at rest under them.
  void rest_states(const Model& m, double t, const Data& d, double* x) const override;
  /// The relabellings, each time the wheels advance one seat spacing.
  void restarts(double t0, double t1, std::vector<double>& out) const override;
  /// At its relabelling: the recycled bay, now the front one, at rest (the rail ahead of the wheels,
  /// where their deflection has decayed), so that what the rear bay held does not come back.
  void jump_states(const Model& m, double t, double* x) const override;
  int workspace_size() const override { return 2 * ndof_; }

  /// The rail's point receptance at track position s (m) of the window at t = 0, m/N: the
  /// displacement per unit harmonic force e^{iωt} there (ω, rad/s), both down, from the same matrices
  /// the run integrates with each support's chain as its dynamic stiffness, and the point's local
  /// compliance (static) added, as a contact sees it.
  std::complex<double> receptance(double omega, double s) const;
  /// The support chain's dynamic stiffness at a rail seat, N/m: pad, seat mass, bed, bed mass and
  /// subgrade, e^{iωt}, without the bed's shear.
  std::complex<double> seat_stiffness(double omega) const;
  /// The whole window's dynamic stiffness K(1 + iωβ) − ω²M with the supports, N/m, over the rail's
  /// coordinates (physical order), then the seat masses', then the bed masses'.
  Eigen::MatrixXcd dynamic_stiffness(double omega) const;

  int bays() const { return bays_; }
  double seat_spacing() const { return d_; }
  /// The global index of the rearmost bay at time t (bay b's seat lies at track position b d).
  int rear_bay(double t) const;

 private:
  struct Wheel {
    const WheelRailContact* contact;
    double x0;
  };
  // Storage of physical node p (0 at the rear) and of physical bay j when the rear bay is b0.
  int node_slot(int p, int b0) const;
  // How many bays the storage is turned from physical order when the rear bay is b0.
  int bay_shift(int b0) const;
  double shift_time(double k) const;
  int bay_slot(int j, int b0) const;
  // The element under track position s, and ξ within it, when the rear bay is b0.
  void locate(double s, int b0, int& element, double& xi) const;
  // The rail's generalized forces −K(u + β u̇) (physical order) into f, gathering u and u̇ from x.
  void elastic_forces(const double* x, int b0, double* f) const;

  std::string name_;
  track::RailSection section_;
  double speed_, d_, h_;
  int per_bay_, bays_, nodes_, ndof_;
  int b0_start_;      ///< rear bay at t = 0, whose storage is in physical order
  double x_rear_;     ///< the rearmost wheel's track position at t = 0, m
  int rear_margin_;   ///< bays behind the rearmost wheel's bay
  double beta_;       ///< stiffness-proportional damping of the rail, s
  double kp_, cp_, m1_, kb_, cb_, m2_, kg_, cg_;
  track::Matrix4 Ke_;  ///< an element's stiffness
  track::Matrix4 Me_;  ///< an element's mass
  BandCholesky mass_;    ///< M, physical order
  Eigen::LDLT<Eigen::MatrixXd> statics_;  ///< the static stiffness, dynamic_stiffness(0)
  double kw_, cw_;
  std::vector<Wheel> wheels_;
  // Offsets in the element's states: u (w, θ per node), u̇, z₁, ż₁, z₂, ż₂.
  int u_, ud_, z1_, z1d_, z2_, z2d_;
};

}  // namespace hstdyn

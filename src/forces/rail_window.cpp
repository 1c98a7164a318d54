#include "hstdyn/forces/rail_window.hpp"

#include <algorithm>
#include <complex>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <Eigen/LU>

#include "hstdyn/forces/wheel_rail_contact.hpp"
#include "hstdyn/track/track_structure.hpp"

namespace hstdyn {

namespace {

// The load P ≥ 0 at which deflection(P) + c P = target on contact w (m, m/N): a bracket grown from
// the Hertz load of the target alone, then bisection refined by Newton steps that stay inside it.
double series_load(const WheelRailContact& w, double target, double c) {
  if (!(target > 0)) return 0.0;
  const auto residual = [&](double P) { return w.deflection(P) + c * P - target; };
  double lo = 0, hi = 1e5;
  while (residual(hi) < 0) hi *= 2;
  double P = 0.5 * (lo + hi);
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double r = residual(P);
    (r < 0 ? lo : hi) = P;
    const double dP = 1e-7 * P, slope = (residual(P + dP) - residual(P - dP)) / (2 * dP);
    const double next = slope > 0 ? P - r / slope : lo - 1;
    P = next > lo && next < hi ? next : 0.5 * (lo + hi);
  }
  return P;
}

}  // namespace

RailWindow::RailWindow(std::string name, const TrackStructureSettings& s, double speed, double x_rear, double x_front)
    : name_(std::move(name)), section_(track::rail_section(s)), speed_(speed), d_(s.seat_spacing),
      per_bay_(s.elements_per_bay), x_rear_(x_rear), kp_(s.pad_stiffness), cp_(s.pad_damping), m1_(s.seat_mass),
      kb_(s.bed_stiffness), cb_(s.bed_damping), m2_(s.bed_mass), kg_(s.subgrade_stiffness), cg_(s.subgrade_damping),
      kw_(s.bed_shear_stiffness), cw_(s.bed_shear_damping) {
  if (per_bay_ < 2 || per_bay_ % 2 != 0) throw std::invalid_argument("track_structure.elements_per_bay: expected an even number ≥ 2");
  h_ = d_ / per_bay_;
  rear_margin_ = static_cast<int>(std::ceil(s.window_beyond / d_));
  bays_ = 2 * rear_margin_ + static_cast<int>(std::ceil((x_front - x_rear) / d_)) + 1;
  nodes_ = bays_ * per_bay_;
  ndof_ = 2 * nodes_;
  b0_start_ = rear_bay(0.0);
  beta_ = s.rail_loss_factor / (2 * std::numbers::pi * track::pinned_pinned_frequency(section_, d_));
  Ke_ = track::beam_stiffness(section_, h_);
  Me_ = track::beam_mass(section_, h_);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(ndof_, ndof_);
  for (int e = 0; e + 1 < nodes_; ++e) M.block<4, 4>(2 * e, 2 * e) += Me_;
  mass_ = BandCholesky(M, 3);
  statics_.compute(dynamic_stiffness(0).real());
  u_ = 0, ud_ = ndof_, z1_ = 2 * ndof_, z1d_ = z1_ + bays_, z2_ = z1d_ + bays_, z2d_ = z2_ + bays_;
}

void RailWindow::add_contact(const WheelRailContact* contact, double x0) { wheels_.push_back({contact, x0}); }

// The rearmost wheel's bay is k from shift_time(k) on.
double RailWindow::shift_time(double k) const { return ((k - 0.5) * d_ - x_rear_) / speed_; }

int RailWindow::rear_bay(double t) const {
  // By the shift times themselves, so that at a restart the state and its labels agree to the bit.
  double k = std::floor((speed_ * t + x_rear_) / d_ + 0.5);
  if (t >= shift_time(k + 1)) k += 1;
  else if (t < shift_time(k)) k -= 1;
  return static_cast<int>(k) - rear_margin_;
}

int RailWindow::bay_shift(int b0) const { return ((b0 - b0_start_) % bays_ + bays_) % bays_; }

int RailWindow::bay_slot(int j, int b0) const { return (j + bay_shift(b0)) % bays_; }

int RailWindow::node_slot(int p, int b0) const { return (p + bay_shift(b0) * per_bay_) % nodes_; }

void RailWindow::locate(double s, int b0, int& element, double& xi) const {
  const double x = (s - (b0 * d_ - d_ / 2)) / h_;
  element = std::clamp(static_cast<int>(std::floor(x)), 0, nodes_ - 2);
  xi = x - element;
}

RailWindow::Point RailWindow::at(double t, double s, const Data& d) const {
  const int b0 = rear_bay(t);
  int e;
  double xi;
  locate(s, b0, e, xi);
  const double* x = state_slot(d);
  const int a = node_slot(e, b0), b = node_slot(e + 1, b0);
  const track::Vector4 u(x[u_ + 2 * a], x[u_ + 2 * a + 1], x[u_ + 2 * b], x[u_ + 2 * b + 1]);
  return {track::beam_shape(section_, h_, xi).dot(u), track::local_compliance(section_, h_, xi)};
}

void RailWindow::elastic_forces(const double* x, int b0, double* f) const {
  double* y = f + ndof_;  // u + β u̇ in physical order, in the second half of the scratch
  // Physical node p is storage node p + shift, wrapped: the storage's first part is the front's.
  const int shift = bay_shift(b0) * per_bay_, wrap = nodes_ - shift;
  for (int p = 0; p < nodes_; ++p) {
    const int k = 2 * (p < wrap ? p + shift : p - wrap);
    y[2 * p] = x[u_ + k] + beta_ * x[ud_ + k];
    y[2 * p + 1] = x[u_ + k + 1] + beta_ * x[ud_ + k + 1];
  }
  std::fill(f, f + ndof_, 0.0);
  for (int e = 0; e + 1 < nodes_; ++e) {
    Eigen::Map<track::Vector4> fe(f + 2 * e);
    fe -= Ke_ * Eigen::Map<const track::Vector4>(y + 2 * e);
  }
}

void RailWindow::add_forces(const Model&, double t, Data& d) const {
  const double* x = state_slot(d);
  double* xd = state_rate_slot(d);
  double* f = work_slot(d);
  const int b0 = rear_bay(t);
  elastic_forces(x, b0, f);
  const int bays_shift = bay_shift(b0), shift = bays_shift * per_bay_, wrap = nodes_ - shift;
  for (int j = 0; j < bays_; ++j) {
    const int p = j * per_bay_ + per_bay_ / 2, k = 2 * (p < wrap ? p + shift : p - wrap);
    const int sb = j < bays_ - bays_shift ? j + bays_shift : j + bays_shift - bays_;
    const double z1 = x[z1_ + sb], z1d = x[z1d_ + sb], z2 = x[z2_ + sb], z2d = x[z2d_ + sb];
    const double Fp = kp_ * (x[u_ + k] - z1) + cp_ * (x[ud_ + k] - z1d);
    const double Fb = kb_ * (z1 - z2) + cb_ * (z1d - z2d);
    f[2 * p] -= Fp;
    xd[z1_ + sb] = z1d;
    xd[z1d_ + sb] = (Fp - Fb) / m1_;
    xd[z2_ + sb] = z2d;
    xd[z2d_ + sb] = (Fb - kg_ * z2 - cg_ * z2d) / m2_;
  }
  if (kw_ > 0 || cw_ > 0)
    for (int j = 0; j + 1 < bays_; ++j) {
      const int a = j < bays_ - bays_shift ? j + bays_shift : j + bays_shift - bays_, b = a + 1 == bays_ ? 0 : a + 1;
      const double S = kw_ * (x[z2_ + a] - x[z2_ + b]) + cw_ * (x[z2d_ + a] - x[z2d_ + b]);
      xd[z2d_ + a] -= S / m2_;
      xd[z2d_ + b] += S / m2_;
    }
  for (const Wheel& w : wheels_) {
    int e;
    double xi;
    locate(speed_ * t + w.x0, b0, e, xi);
    Eigen::Map<track::Vector4>(f + 2 * e) -= track::beam_shape(section_, h_, xi) * w.contact->load(d);
  }
  mass_.solve(f);
  for (int i = 0; i < ndof_; ++i) xd[u_ + i] = x[ud_ + i];
  for (int p = 0; p < nodes_; ++p) {
    const int k = 2 * (p < wrap ? p + shift : p - wrap);
    xd[ud_ + k] = f[2 * p];
    xd[ud_ + k + 1] = f[2 * p + 1];
  }
}

double RailWindow::potential_energy(const Model&, double t, const Data& d) const {
  const double* x = state_slot(d);
  const int b0 = rear_bay(t);
  double V = 0;
  for (int e = 0; e + 1 < nodes_; ++e) {
    const int a = 2 * node_slot(e, b0), b = 2 * node_slot(e + 1, b0);
    const track::Vector4 u(x[u_ + a], x[u_ + a + 1], x[u_ + b], x[u_ + b + 1]);
    V += 0.5 * u.dot(Ke_ * u);
  }
  for (int j = 0; j < bays_; ++j) {
    const int k = 2 * node_slot(j * per_bay_ + per_bay_ / 2, b0), sb = bay_slot(j, b0);
    const double w = x[u_ + k], z1 = x[z1_ + sb], z2 = x[z2_ + sb];
    V += 0.5 * (kp_ * (w - z1) * (w - z1) + kb_ * (z1 - z2) * (z1 - z2) + kg_ * z2 * z2);
    if (j + 1 < bays_) {
      const double s = z2 - x[z2_ + bay_slot(j + 1, b0)];
      V += 0.5 * kw_ * s * s;
    }
  }
  return V;
}

double RailWindow::kinetic_energy(const Model&, double t, const Data& d) const {
  const double* x = state_slot(d);
  const int b0 = rear_bay(t);
  double T = 0;
  for (int e = 0; e + 1 < nodes_; ++e) {
    const int a = 2 * node_slot(e, b0), b = 2 * node_slot(e + 1, b0);
    const track::Vector4 v(x[ud_ + a], x[ud_ + a + 1], x[ud_ + b], x[ud_ + b + 1]);
    T += 0.5 * v.dot(Me_ * v);
  }
  for (int j = 0; j < bays_; ++j) T += 0.5 * (m1_ * x[z1d_ + j] * x[z1d_ + j] + m2_ * x[z2d_ + j] * x[z2d_ + j]);
  return T;
}

std::vector<ElementState> RailWindow::states() const {
  std::vector<ElementState> s;
  s.reserve(static_cast<std::size_t>(2 * ndof_ + 4 * bays_));
  for (const char* rate : {"", "_rate"})
    for (int i = 0; i < nodes_; ++i) {
      const std::string n = std::to_string(i);
      s.push_back({name_ + "_w" + n + rate, *rate ? "m/s" : "m"});
      s.push_back({name_ + "_theta" + n + rate, *rate ? "rad/s" : "rad"});
    }
  for (const char* part : {"_seat", "_seat_rate", "_bed", "_bed_rate"})
    for (int j = 0; j < bays_; ++j)
      s.push_back({name_ + part + std::to_string(j), std::string(part).ends_with("rate") ? "m/s" : "m"});
  return s;
}

void RailWindow::rest_states(const Model& m, double t, const Data& d, double* x) const {
  const int b0 = rear_bay(t);
  const std::size_t n = wheels_.size();
  // Each wheel's static influence: the rail's response g_j to a unit load down at wheel j.
  std::vector<Eigen::VectorXd> g(n, Eigen::VectorXd::Zero(ndof_ + 2 * bays_));
  std::vector<int> element(n);
  std::vector<track::Vector4> N(n);
  std::vector<double> compliance(n), gap(n), P(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    double xi;
    locate(speed_ * t + wheels_[j].x0, b0, element[j], xi);
    N[j] = track::beam_shape(section_, h_, xi);
    compliance[j] = track::local_compliance(section_, h_, xi);
    g[j].segment<4>(2 * element[j]) = -N[j];
    g[j] = statics_.solve(g[j]);
    gap[j] = wheels_[j].contact->rigid_compression(m, t, d);
  }
  // Flex(i, j): the deflection down at wheel i per newton down at wheel j.
  Eigen::MatrixXd flex(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) flex(i, j) = -N[i].dot(g[j].segment<4>(2 * element[i]));
  // The loads by Gauss–Seidel over the wheels, each a monotone scalar solve; the rail couples the
  // wheels of a bogie by a few per cent, so that the sweeps contract fast.
  for (int sweep = 0; sweep < 100; ++sweep) {
    double change = 0, scale = 1;
    for (std::size_t i = 0; i < n; ++i) {
      double others = 0;
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) others += flex(i, j) * P[j];
      const double next = series_load(*wheels_[i].contact, gap[i] - others, compliance[i] + flex(i, i));
      change = std::max(change, std::abs(next - P[i]));
      scale = std::max(scale, next);
      P[i] = next;
    }
    if (change <= 1e-13 * scale) break;
  }
  Eigen::VectorXd u = Eigen::VectorXd::Zero(ndof_ + 2 * bays_);
  for (std::size_t j = 0; j < n; ++j) u += P[j] * g[j];
  std::fill(x, x + 2 * ndof_ + 4 * bays_, 0.0);
  for (int p = 0; p < nodes_; ++p) {
    const int k = 2 * node_slot(p, b0);
    x[u_ + k] = u[2 * p];
    x[u_ + k + 1] = u[2 * p + 1];
  }
  for (int j = 0; j < bays_; ++j) {
    const int sb = bay_slot(j, b0);
    x[z1_ + sb] = u[ndof_ + j];
    x[z2_ + sb] = u[ndof_ + bays_ + j];
  }
}

std::complex<double> RailWindow::seat_stiffness(double omega) const {
  using C = std::complex<double>;
  const C i(0, 1);
  const C g = kg_ + i * omega * cg_, b = kb_ + i * omega * cb_, p = kp_ + i * omega * cp_;
  const C below2 = g - m2_ * omega * omega;                     // the bed mass on the subgrade
  const C below1 = b * below2 / (b + below2) - m1_ * omega * omega;  // the seat mass on the bed
  return p * below1 / (p + below1);
}

Eigen::MatrixXcd RailWindow::dynamic_stiffness(double omega) const {
  using C = std::complex<double>;
  const C i(0, 1);
  const int n = ndof_ + 2 * bays_;
  Eigen::MatrixXcd D = Eigen::MatrixXcd::Zero(n, n);
  const Eigen::Matrix4cd De = Ke_.cast<C>() * C(1, omega * beta_) - omega * omega * Me_.cast<C>();
  for (int e = 0; e + 1 < nodes_; ++e) D.block<4, 4>(2 * e, 2 * e) += De;
  const C kp = kp_ + i * omega * cp_, kb = kb_ + i * omega * cb_, kg = kg_ + i * omega * cg_,
          kw = kw_ + i * omega * cw_;
  // The springs joining coordinates a and b (b < 0: the ground).
  const auto join = [&](int a, int b, C k) {
    D(a, a) += k;
    if (b < 0) return;
    D(b, b) += k;
    D(a, b) -= k;
    D(b, a) -= k;
  };
  for (int j = 0; j < bays_; ++j) {
    const int w = 2 * (j * per_bay_ + per_bay_ / 2), z1 = ndof_ + j, z2 = ndof_ + bays_ + j;
    join(w, z1, kp);
    join(z1, z2, kb);
    join(z2, -1, kg);
    D(z1, z1) -= omega * omega * m1_;
    D(z2, z2) -= omega * omega * m2_;
    if (j + 1 < bays_) join(z2, z2 + 1, kw);
  }
  return D;
}

std::complex<double> RailWindow::receptance(double omega, double s) const {
  using C = std::complex<double>;
  int e;
  double xi;
  locate(s, b0_start_, e, xi);
  const track::Vector4 N = track::beam_shape(section_, h_, xi);
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(ndof_ + 2 * bays_);
  f.segment<4>(2 * e) = N.cast<C>();
  const Eigen::VectorXcd u = dynamic_stiffness(omega).partialPivLu().solve(f);
  return N.cast<C>().dot(u.segment<4>(2 * e)) + track::local_compliance(section_, h_, xi);
}

void RailWindow::restarts(double t0, double t1, std::vector<double>& out) const {
  for (double k = rear_bay(t0) + rear_margin_ + 1;; ++k) {
    const double tk = shift_time(k);
    if (tk > t1) break;
    if (tk > t0) out.push_back(tk);
  }
}

void RailWindow::jump_states(const Model&, double t, double* x) const {
  const int b0 = rear_bay(t);
  if (t != shift_time(b0 + rear_margin_)) return;  // another element's restart
  // The bay that was the rearmost is the front one now: the rail ahead of the wheels, at rest.
  for (int p = nodes_ - per_bay_; p < nodes_; ++p) {
    const int k = 2 * node_slot(p, b0);
    x[u_ + k] = x[u_ + k + 1] = x[ud_ + k] = x[ud_ + k + 1] = 0;
  }
  const int sb = bay_slot(bays_ - 1, b0);
  x[z1_ + sb] = x[z1d_ + sb] = x[z2_ + sb] = x[z2d_ + sb] = 0;
}

}  // namespace hstdyn

#include "hstdyn/sim/system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hstdyn/forces/force_element.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/sim/statics.hpp"

namespace hstdyn {

System::System(std::shared_ptr<const Model> model) : model_(std::move(model)) {
  const Model& m = *model_;
  // A body's active coordinates are numbered together (build_model), so each is one slice.
  for (const Part::Kind kind : {Part::Kind::coordinates, Part::Kind::rates}) {
    const int base = kind == Part::Kind::coordinates ? 0 : m.nq;
    for (const Body& b : m.bodies) {
      int first = -1, count = 0;
      for (const int i : b.index)
        if (i >= 0) {
          if (first < 0) first = i;
          ++count;
        }
      if (count > 0) parts_.push_back({b.name, kind, base + first, count});
    }
  }
  for (const auto& e : m.elements)
    if (const auto n = static_cast<int>(e->states().size()); n > 0)
      parts_.push_back({e->name(), Part::Kind::states, 2 * m.nq + e->state_offset(), n});
}

void System::rhs(double t, const double* y, double* ydot, Data& d) const { hstdyn::rhs(*model_, t, y, ydot, d); }

namespace {
void sort_unique(std::vector<double>& t) {
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
}
}  // namespace

std::vector<double> System::breakpoints(double t0, double t1) const {
  std::vector<double> out;
  for (const auto& e : model_->elements) {
    e->breakpoints(t0, t1, out);
    e->restarts(t0, t1, out);
  }
  sort_unique(out);
  return out;
}

std::vector<double> System::restarts(double t0, double t1) const {
  std::vector<double> out;
  for (const auto& e : model_->elements) e->restarts(t0, t1, out);
  sort_unique(out);
  return out;
}

void System::jump(double t, double* y) const {
  const Model& m = *model_;
  for (const auto& e : m.elements) e->jump_states(m, t, y + 2 * m.nq + e->state_offset());
}

Eigen::VectorXd System::absolute_tolerances(double position, double velocity) const {
  const Model& m = *model_;
  const int n = m.nq;
  Eigen::VectorXd atol(m.state_size());
  atol.head(n).setConstant(position);
  atol.segment(n, n).setConstant(velocity);
  for (const auto& e : m.elements) {
    const auto states = e->states();
    for (std::size_t i = 0; i < states.size(); ++i)
      atol[2 * n + e->state_offset() + static_cast<int>(i)] =
          states[i].unit == "m" || states[i].unit == "rad" ? position : velocity;
  }
  return atol;
}

std::vector<double> System::time_scales(double t, const Eigen::VectorXd& q) const {
  const Model& m = *model_;
  Eigen::MatrixXd K, C;
  linearise(m, t, q, K, C);
  std::vector<double> out;
  for (const Part& p : parts_) {
    if (p.kind == Part::Kind::states) {
      out.push_back(0.0);
      continue;
    }
    const int first = p.kind == Part::Kind::coordinates ? p.offset : p.offset - m.nq;
    double shortest = std::numeric_limits<double>::infinity();
    for (int i = first; i < first + p.size; ++i)
      if (K(i, i) > 0) shortest = std::min(shortest, 2 * std::numbers::pi * std::sqrt(m.mass_diag[i] / K(i, i)));
    out.push_back(shortest);
  }
  return out;
}

}  // namespace hstdyn

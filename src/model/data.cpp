#include "hstdyn/model/data.hpp"

#include <stdexcept>

#include "hstdyn/track/track.hpp"

namespace hstdyn {

Data make_data(const Model& model) {
  // A modal body's track frame would bring inertial forces on its modes that are not modelled.
  if (!model.modal_bodies.empty() && model.track && !model.track->layout().straight())
    throw std::invalid_argument("a model with a modal body runs on straight track only");
  Data d;
  const auto nb = model.bodies.size();
  d.q = Eigen::VectorXd::Zero(model.nc);
  d.v = Eigen::VectorXd::Zero(model.nc);
  d.f = Eigen::VectorXd::Zero(model.nc);
  d.frame.assign(nb, Vec6::Zero());
  d.frame_rate.assign(nb, Vec6::Zero());
  d.gen_force = Eigen::VectorXd::Zero(model.nq);
  d.x = Eigen::VectorXd::Zero(model.nx);
  d.xdot = Eigen::VectorXd::Zero(model.nx);
  d.outputs.assign(static_cast<std::size_t>(model.num_outputs), 0.0);
  d.work.assign(static_cast<std::size_t>(model.work_size), 0.0);
  return d;
}

}  // namespace hstdyn

#pragma once
/// @file
/// Mutable per-run data: body states, accumulated forces and the elements' outputs. Sized once by
/// make_data(); nothing in the right-hand side allocates. The bodies' coordinates form one flat
/// state, each body's at its Body::offset (model/body.hpp): a rigid body's six, a modal body's modes.

#include <array>
#include <vector>

#include "hstdyn/model/model.hpp"

namespace hstdyn {

struct Data {
  /// Every body's coordinates (a rigid body's x, y, z in m, roll, pitch, yaw in rad; a modal body's
  /// η in m); locked coordinates are 0.
  Eigen::VectorXd q;
  Eigen::VectorXd v;  ///< their time derivatives, m/s and rad/s
  /// The generalized forces on them: a rigid body's force (N) and moment about its centre of mass
  /// (N·m), vehicle axes; a modal body's Φᵀ F (N).
  Eigen::VectorXd f;
  Eigen::VectorXd gen_force;  ///< generalized force over the active coordinates
  Eigen::VectorXd x;     ///< the elements' internal states, each element's at its state_offset()
  Eigen::VectorXd xdot;  ///< their rates, written by the elements' add_forces

  /// On a layout that is not straight: per body, the offset of its track frame from the vehicle's
  /// (0, Δy, Δz, Δφ, 0, Δψ; m and rad) and its rate (track/layout.hpp). Off straight track, points
  /// on bodies move with them (forces/force_element.hpp).
  bool framed = false;
  std::vector<Vec6> frame, frame_rate;
  /// The elements' outputs, each element's at its output_offset() (forces/force_element.hpp).
  std::vector<double> outputs;
  /// The elements' scratch space, each element's at its work offset (forces/force_element.hpp).
  std::vector<double> work;
};

Data make_data(const Model& model);

/// The six coordinates of the rigid body at `offset` (its Body::offset) in q, v or f of a Data.
inline auto rigid_coords(const Eigen::VectorXd& x, int offset) { return x.segment<kRigidCoordinates>(offset); }
inline auto rigid_coords(Eigen::VectorXd& x, int offset) { return x.segment<kRigidCoordinates>(offset); }

}  // namespace hstdyn

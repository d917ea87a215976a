#pragma once
/// @file
/// A sphere: the one type of the project's spheres. Fitted and imported sets hold it per link
/// (fit::SphereSet), the control-point model derives its control and body spheres from it
/// (control_model.h), and the runtime its model spheres (runtime/controller_model.h).
#include <Eigen/Core>

namespace sg::config {

/// A center and a radius.
struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< in the frame its owner names
  double radius = 0;                                 ///< geometric radius (no margin)
};

}  // namespace sg::config

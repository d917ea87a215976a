#pragma once
// A coarse but provably conservative sphere model straight from the meshes, with no fitting:
// each moving link's rigid-body mesh is cut into slices along its principal axis and every
// slice's triangles are enclosed by one sphere (a ball holding a triangle's three vertices
// holds the triangle). Used by the simulation tests and benchmarks as a model that does
// not depend on the fitter, and as a reference the fitted models must beat on tightness.
#include <string>
#include <vector>

#include "sphereguard/config/control_document.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::sim {

// `count` spheres along the mesh's principal axis that together contain every triangle
// (centers and radii in the mesh's frame; fewer when slices are empty). Link and frame unset.
std::vector<config::ControlSphere> enclosingSliceSpheres(const robot::Mesh& mesh, int count);

// Arms from `arms` (the first two are the simulated pair); margins rho/2, the controller
// parameters' defaults with rho. Links without geometry get no spheres.
config::ControlDocument coarseSphereModel(const robot::RobotModel& robot, const std::vector<robot::ArmSpec>& arms,
                                          robot::GeometryKind kind, int spheres_per_link, double rho = 0.05);

}  // namespace sg::sim

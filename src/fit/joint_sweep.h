#pragma once
// Spheres for a link that slides on a prismatic joint outside every arm (a gripper finger):
// the controller holds such joints at 0, so the spheres must cover the link wherever the
// joint may put it. Copies of the spheres fitted at q = 0, set along the axis at K evenly
// spaced q over [lower, upper] and each grown by half the spacing, contain the swept union:
// a point of the link at any q is within half a step of the same point at the nearest copy.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sphereguard/fit/sphere_set.h"

namespace sg::fit {

struct JointSweep {
  std::vector<Sphere> spheres;
  int copies = 1;
  double growth = 0;  // [m] added to every radius (half the spacing)
};

// `axis`: the joint axis in the link's frame (unit). The spacing is chosen so that the growth
// is at most a quarter of the smallest radius (and 2 mm at least), capped at 9 copies.
JointSweep sweepAlongPrismaticJoint(const std::vector<Sphere>& spheres, const Eigen::Vector3d& axis, double lower,
                                    double upper);

}  // namespace sg::fit

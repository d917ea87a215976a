#include "sphereguard/fit/joint_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sg::fit {

JointSweep sweepAlongPrismaticJoint(const std::vector<Sphere>& spheres, const Eigen::Vector3d& axis, double lower,
                                    double upper) {
  JointSweep out;
  const double travel = upper - lower;
  if (spheres.empty() || !(travel > 0) || !std::isfinite(travel)) {
    out.spheres = spheres;
    return out;
  }
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& s : spheres) smallest = std::min(smallest, s.radius);
  const double wanted_growth = std::max(0.002, 0.25 * smallest);
  // K copies have K − 1 gaps of travel / (K − 1); the growth is half of one.
  out.copies = std::clamp(static_cast<int>(std::ceil(travel / (2 * wanted_growth))) + 1, 2, 9);
  const double spacing = travel / (out.copies - 1);
  out.growth = 0.5 * spacing;
  for (int k = 0; k < out.copies; ++k) {
    const double q = lower + spacing * k;
    for (const auto& s : spheres) out.spheres.push_back({s.center + q * axis, s.radius + out.growth});
  }
  return out;
}

}  // namespace sg::fit

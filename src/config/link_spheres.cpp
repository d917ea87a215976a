#include "sphereguard/config/link_spheres.h"

#include <Eigen/Geometry>
#include <cmath>

namespace sg::config {
namespace {

LinkSphereList& listFor(std::vector<LinkSphereList>& lists, const std::string& link) {
  for (auto& list : lists)
    if (list.link == link) return list;
  lists.push_back({link, {}});
  return lists.back();
}

// A center brought back into its link through the inverse of the transform that took it
// out carries that round trip's rounding (0.01 → 0.009999999999999995). Coordinates within
// a picometre of a multiple of one are snapped to it: far below what any mesh or fit
// resolves (coverage is certified to 0.1 mm), and what the user wrote comes back unchanged.
Eigen::Vector3d withoutRoundTripNoise(const Eigen::Vector3d& center) {
  constexpr double kQuantum = 1e-12;  // [m]
  Eigen::Vector3d out = center;
  for (int d = 0; d < 3; ++d) {
    if (!(std::abs(center[d]) < 1e3)) continue;  // beyond a km the quantum is below a double's step
    const double snapped = std::round(center[d] / kQuantum) * kQuantum;
    if (std::abs(snapped - center[d]) < 0.5 * kQuantum) out[d] = snapped;
  }
  return out;
}

}  // namespace

std::vector<LinkSphereList> spheresPerLink(const ControlModel& model) {
  std::vector<LinkSphereList> lists;
  for (const auto& arm : model.arms)
    for (const auto& sphere : arm.spheres) {
      Eigen::Vector3d center = sphere.center;
      for (const auto& attached : arm.attached_links)
        if (attached.link == sphere.link) center = withoutRoundTripNoise(attached.offset.inverse() * sphere.center);
      listFor(lists, sphere.link).spheres.push_back({center, sphere.radius});
    }
  for (const auto& sphere : model.body) {
    Eigen::Vector3d center = sphere.center;
    for (const auto& link : model.body_links)
      if (link.link == sphere.link) center = withoutRoundTripNoise(link.pose.inverse() * sphere.center);
    listFor(lists, sphere.link).spheres.push_back({center, sphere.radius});
  }
  return lists;
}

}  // namespace sg::config

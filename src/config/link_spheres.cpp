#include "config/link_spheres.h"

#include <Eigen/Geometry>

namespace sg::config {
namespace {

LinkSphereList& listFor(std::vector<LinkSphereList>& lists, const std::string& link) {
  for (auto& list : lists)
    if (list.link == link) return list;
  lists.push_back({link, {}});
  return lists.back();
}

}  // namespace

std::vector<LinkSphereList> spheresPerLink(const ControlModel& model) {
  std::vector<LinkSphereList> lists;
  for (const auto& arm : model.arms)
    for (const auto& sphere : arm.spheres) {
      Eigen::Vector3d center = sphere.center;
      for (const auto& attached : arm.attached_links)
        if (attached.link == sphere.link) center = attached.offset.inverse() * sphere.center;
      listFor(lists, sphere.link).spheres.push_back({center, sphere.radius});
    }
  for (const auto& sphere : model.body) {
    Eigen::Vector3d center = sphere.center;
    for (const auto& link : model.body_links)
      if (link.link == sphere.link) center = link.pose.inverse() * sphere.center;
    listFor(lists, sphere.link).spheres.push_back({center, sphere.radius});
  }
  return lists;
}

}  // namespace sg::config

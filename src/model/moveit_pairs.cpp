#include "sphereguard/model/moveit_pairs.h"

#include <algorithm>
#include <string>

#include "sphereguard/config/link_spheres.h"
#include "sphereguard/model/curobo_export.h"

namespace sg::model {

std::vector<config::DisabledPair> moveitDisabledPairs(const robot::RobotModel& robot, const config::ControlModel& model) {
  auto bodyLinks = [&](const std::string& link) {
    std::vector<std::string> links = bodyLinksWithGeometry(robot, link, robot::GeometryKind::Collision);
    if (std::find(links.begin(), links.end(), link) == links.end()) links.insert(links.begin(), link);
    return links;
  };
  std::vector<config::DisabledPair> pairs;
  for (const auto& ignored : model.ignored_pairs) {
    const std::string reason = config::moveitReason(ignored.reason);
    for (const auto& a : bodyLinks(ignored.link_a))
      for (const auto& b : bodyLinks(ignored.link_b)) pairs.push_back({a, b, reason});
  }
  for (const auto& link : config::spheresPerLink(model)) {
    const auto links = bodyLinks(link.link);
    for (size_t i = 0; i < links.size(); ++i)
      for (size_t j = i + 1; j < links.size(); ++j) pairs.push_back({links[i], links[j], "Adjacent"});
  }
  return pairs;
}

}  // namespace sg::model

#include "sphereguard/config/srdf.h"

#include <algorithm>
#include <set>
#include <tuple>
#include <utility>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/xml_text.h"

namespace sg::config {

std::string moveitReason(const std::string& ignored_reason) {
  if (ignored_reason == "adjacent") return "Adjacent";
  if (ignored_reason == "default") return "Default";
  if (ignored_reason == "always") return "Always";
  if (ignored_reason == "never" || ignored_reason == "always_near") return "Never";
  if (ignored_reason == "user") return "User";
  throw Error(ErrorKind::Internal, "srdf", ignored_reason, "unknown ignored-pair reason");
}

std::string srdfText(const std::string& robot_name, std::vector<DisabledPair> pairs, const std::string& comment) {
  for (auto& pair : pairs)
    if (pair.link2 < pair.link1) std::swap(pair.link1, pair.link2);
  std::set<std::pair<std::string, std::string>> seen;
  std::vector<DisabledPair> kept;
  for (const auto& pair : pairs)
    if (pair.link1 != pair.link2 && seen.insert({pair.link1, pair.link2}).second) kept.push_back(pair);
  std::stable_sort(kept.begin(), kept.end(), [](const DisabledPair& a, const DisabledPair& b) {
    return std::tie(a.link1, a.link2) < std::tie(b.link1, b.link2);
  });
  std::string text = "<?xml version=\"1.0\"?>\n";
  if (!comment.empty()) text += "<!-- " + comment + " -->\n";
  text += "<robot name=\"" + xmlEscape(robot_name) + "\">\n";
  for (const auto& pair : kept)
    text += "  <disable_collisions link1=\"" + xmlEscape(pair.link1) + "\" link2=\"" + xmlEscape(pair.link2) +
            "\" reason=\"" + xmlEscape(pair.reason) + "\"/>\n";
  text += "</robot>\n";
  return text;
}

void writeSrdf(const std::filesystem::path& path, const std::string& robot_name, const std::vector<DisabledPair>& pairs,
               const std::string& comment) {
  writeFileAtomically(path, srdfText(robot_name, pairs, comment));
}

}  // namespace sg::config

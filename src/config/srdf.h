#pragma once
// MoveIt's SRDF of the link pairs whose collisions are not checked: the ignored pairs of a
// control model, as `<disable_collisions link1 link2 reason/>` lines (reasons as MoveIt's
// setup assistant writes them), to merge into a MoveIt config's SRDF.
#include <filesystem>
#include <string>
#include <vector>

namespace sg::config {

struct DisabledPair {
  std::string link1, link2;  // URDF link names
  std::string reason;        // "Adjacent" | "Default" | "Always" | "Never" | "User"
};

// MoveIt's reason for one of our ignored-pair reasons (control_model.h). "always_near" pairs
// never touch in the sampled poses, so for collision checking they are "Never".
// Throws sg::Error(Internal) for an unknown reason.
std::string moveitReason(const std::string& ignored_reason);

// The SRDF text: pairs ordered (link1 < link2 within a pair, then by names), repeats dropped
// (the first reason in `pairs` order wins), names XML-escaped. `comment` goes on top.
std::string srdfText(const std::string& robot_name, std::vector<DisabledPair> pairs, const std::string& comment);

// Writes srdfText atomically.
void writeSrdf(const std::filesystem::path& path, const std::string& robot_name, const std::vector<DisabledPair>& pairs,
               const std::string& comment);

}  // namespace sg::config

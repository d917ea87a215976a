#include "sphereguard/robot/arm_naming.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace sg::robot {
namespace {

std::vector<std::string> nameTokens(const std::string& name) {
  // Split at anything that is not a letter: "arm_l_link2" → arm, l, link; "leftArm1" → leftarm.
  std::vector<std::string> tokens;
  std::string current;
  for (char c : name) {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      current += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!current.empty()) {
      tokens.push_back(current);
      current.clear();
    }
  }
  if (!current.empty()) tokens.push_back(current);
  return tokens;
}

// Every link and joint from the arm's first joint down to its tip.
std::vector<std::string> chainNames(const RobotModel& model, const ArmProposal& arm) {
  std::vector<std::string> names;
  for (const Link* link = &model.link(arm.tip_link); link->name != arm.base_link && !link->parent_joint.empty();) {
    names.push_back(link->name);
    names.push_back(link->parent_joint);
    link = &model.link(model.findJoint(link->parent_joint)->parent_link);
  }
  return names;
}

struct SideVotes {
  int left = 0, right = 0, names = 0;
  std::vector<std::string> examples;  // a few names that voted for the winning side
  std::string side() const { return left > right ? "left" : right > left ? "right" : ""; }
};

SideVotes voteSides(const std::vector<std::string>& names) {
  SideVotes votes;
  votes.names = static_cast<int>(names.size());
  for (const auto& name : names) {
    const std::string side = sideNamedBy(name);
    if (side == "left") ++votes.left;
    if (side == "right") ++votes.right;
  }
  for (const auto& name : names)
    if (!votes.side().empty() && sideNamedBy(name) == votes.side() && votes.examples.size() < 3)
      votes.examples.push_back(name);
  return votes;
}

// Where an arm starts: its first moving link at the zero pose (arms that branch from one
// torso link share a base link, not a shoulder).
Eigen::Vector3d shoulderAtZero(const RobotModel& model, const ArmProposal& arm) {
  const Link* link = &model.link(arm.tip_link);
  const Link* first_moving = link;
  while (!link->parent_joint.empty()) {
    const Joint& joint = *model.findJoint(link->parent_joint);
    if (joint.movable()) first_moving = link;
    if (joint.parent_link == arm.base_link) break;
    link = &model.link(joint.parent_link);
  }
  return model.zeroPose(first_moving->name).translation();
}

std::string voteText(const SideVotes& votes) {
  std::string examples;
  for (const auto& e : votes.examples) examples += (examples.empty() ? "" : ", ") + e;
  return std::to_string(std::max(votes.left, votes.right)) + " of " + std::to_string(votes.names) +
         " link and joint names on the chain say " + votes.side() + " (" + examples + ")";
}

}  // namespace


std::string sideNamedBy(const std::string& name) {
  bool left = false, right = false;
  for (const auto& token : nameTokens(name)) {
    left = left || token == "l" || token == "lft" || token.find("left") != std::string::npos;
    right = right || token == "r" || token == "rgt" || token.find("right") != std::string::npos;
  }
  if (left == right) return "";
  return left ? "left" : "right";
}

std::string proposeToolFrame(const RobotModel& model, const std::string& tip) {
  // The links fixed to the tip (recursively), with their depth below it.
  std::vector<std::pair<std::string, int>> fixed;
  std::vector<std::pair<std::string, int>> stack{{tip, 0}};
  while (!stack.empty()) {
    const auto [name, depth] = stack.back();
    stack.pop_back();
    for (const auto& joint_name : model.link(name).child_joints) {
      const Joint& joint = *model.findJoint(joint_name);
      if (joint.kind != JointKind::Fixed) continue;
      fixed.emplace_back(joint.child_link, depth + 1);
      stack.emplace_back(joint.child_link, depth + 1);
    }
  }
  if (fixed.empty()) return "";
  // What the name says, best first: a tool or TCP frame, an end-effector frame, a grasp
  // frame, the gripper or hand, the flange.
  auto rank = [](const std::string& name) {
    int best = 0;
    for (const auto& token : nameTokens(name)) {
      if (token.rfind("tool", 0) == 0 || token == "tcp") best = std::max(best, 5);
      if (token == "ee" || token == "eef" || token == "endeffector" || token == "effector") best = std::max(best, 4);
      if (token.rfind("grasp", 0) == 0) best = std::max(best, 3);
      if (token.rfind("gripper", 0) == 0 || token == "hand") best = std::max(best, 2);
      if (token == "flange") best = std::max(best, 1);
    }
    return best;
  };
  std::string chosen;
  int chosen_rank = 0, chosen_depth = -1;
  for (const auto& [name, depth] : fixed) {
    const int r = rank(name);
    if (r > chosen_rank || (r == chosen_rank && r > 0 && depth > chosen_depth)) {
      chosen = name;
      chosen_rank = r;
      chosen_depth = depth;
    }
  }
  if (!chosen.empty()) return chosen;
  // No name says it: the end of a single chain of fixed links, else none.
  const bool single_chain = std::all_of(fixed.begin(), fixed.end(), [&](const auto& f) {
    int same_depth = 0;
    for (const auto& g : fixed) same_depth += g.second == f.second;
    return same_depth == 1;
  });
  if (!single_chain) return "";
  return std::max_element(fixed.begin(), fixed.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
}

// The arms proposeArms finds, named (see the header), in tree order.
static std::vector<NamedArm> nameArms(const RobotModel& model) {
  const std::vector<ArmProposal> proposals = model.proposeArms();
  std::vector<NamedArm> arms;
  for (const auto& p : proposals) arms.push_back({{"", p.base_link, p.tip_link, ""}, p.movable_joints, ""});
  if (arms.size() == 1) {
    arms[0].spec.name = "arm";
    arms[0].evidence = "the only chain of >= 6 movable joints";
    return arms;
  }
  std::vector<SideVotes> votes;
  for (const auto& p : proposals) votes.push_back(voteSides(chainNames(model, p)));

  if (arms.size() == 2) {
    const std::string a = votes[0].side(), b = votes[1].side();
    if (!a.empty() && !b.empty() && a != b) {
      for (int i = 0; i < 2; ++i) {
        arms[i].spec.name = votes[i].side();
        arms[i].evidence = voteText(votes[i]);
      }
      return arms;
    }
    if (a.empty() != b.empty()) {  // one arm's names say its side: the other is the other side
      const int named = a.empty() ? 1 : 0;
      arms[named].spec.name = votes[named].side();
      arms[named].evidence = voteText(votes[named]);
      arms[1 - named].spec.name = votes[named].side() == "left" ? "right" : "left";
      arms[1 - named].evidence = "the other arm's names say " + votes[named].side();
      return arms;
    }
    // REP 103: x forward, y left. The shoulders decide; arms sharing a shoulder height and
    // side (a single column) fall back to where the tips are at the zero pose.
    double y0 = shoulderAtZero(model, proposals[0]).y(), y1 = shoulderAtZero(model, proposals[1]).y();
    std::string where = "first joint";
    if (std::abs(y0 - y1) < 1e-6) {
      y0 = model.zeroPose(proposals[0].tip_link).translation().y();
      y1 = model.zeroPose(proposals[1].tip_link).translation().y();
      where = "tip";
    }
    const bool first_is_left = y0 >= y1;
    const std::string why = a.empty() ? "no side in the names" : "both arms' names say " + a;
    arms[0].spec.name = first_is_left ? "left" : "right";
    arms[1].spec.name = first_is_left ? "right" : "left";
    for (int i = 0; i < 2; ++i) {
      const double y = i == 0 ? y0 : y1;
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "%.3f", y);
      arms[i].evidence = why + "; its " + where + " is at y = " + buffer + " m at the zero pose, " +
                         ((i == 0) == first_is_left ? "the larger" : "the smaller") + " y (REP 103: +y is left)";
    }
    return arms;
  }
  // Three or more: side names only when they are all different, else numbered.
  for (size_t i = 0; i < arms.size(); ++i) {
    arms[i].spec.name = "arm" + std::to_string(i + 1);
    arms[i].evidence = "one of " + std::to_string(arms.size()) + " chains, numbered in tree order";
  }
  return arms;
}

std::vector<NamedArm> proposeNamedArms(const RobotModel& model) {
  std::vector<NamedArm> arms = nameArms(model);
  if (arms.size() == 2 && arms[1].spec.name == "left") std::swap(arms[0], arms[1]);  // left first, as configs list them
  for (auto& arm : arms) arm.spec.tool = proposeToolFrame(model, arm.spec.tip);
  return arms;
}

}  // namespace sg::robot

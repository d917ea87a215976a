#include "sphereguard/sim/home_search.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "sphereguard/runtime/controller.h"
#include "sphereguard/sim/joint_sampling.h"

namespace sg::sim {
namespace {

constexpr int kMaxDraws = 6000;
constexpr uint64_t kSeed = 0x5eedu;  // fixed: the home is part of the robot, not of a batch

// The arm's length scale: the distance from its first joint to its tool, summed link by link
// at the zero pose (the most it can reach).
double reachOf(const kin::Chain& chain) {
  kin::ChainPose pose(chain.dof());
  chain.forward(Eigen::VectorXd::Zero(chain.dof()), pose);
  double reach = 0;
  for (int k = 1; k < chain.dof(); ++k) reach += (pose.origins.col(k) - pose.origins.col(k - 1)).norm();
  return reach + (pose.tip.translation() - pose.origins.col(chain.dof() - 1)).norm();
}

struct ArmCheck {
  bool in_front = false;
  bool regular = false;  // the tool's position Jacobian is well away from singular
};

// `pose`: the chain's forward kinematics at the candidate.
ArmCheck checkArm(const kin::Chain& chain, const kin::ChainPose& pose, double reach) {
  ArmCheck check;
  // In front: the tool at least a fifth of the reach ahead (+x) of the shoulder.
  check.in_front = pose.tip.translation().x() - pose.origins.col(0).x() >= 0.2 * reach;
  Eigen::MatrixXd jacobian(6, chain.dof());
  chain.tipJacobian(pose, jacobian);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian.topRows<3>());
  check.regular = svd.singularValues()(2) >= 0.05 * reach;
  return check;
}

}  // namespace

HomeSearch searchHomePose(const config::ControlModel& model, const std::array<std::optional<Eigen::VectorXd>, 2>& given) {
  // A one-arm robot: the placeholder arm has nothing to search and no tool to face.
  const bool one_arm = config::isPaddedOneArm(model);
  std::array<std::optional<Eigen::VectorXd>, 2> configured = given;
  if (one_arm) configured[1] = Eigen::VectorXd();
  runtime::Controller controller{runtime::ControllerModel(model)};
  runtime::Input input = controller.makeInput();
  auto betaAt = [&](const std::array<Eigen::VectorXd, 2>& q) {
    controller.reset();
    for (int a = 0; a < 2; ++a) input.arms[a].q = q[static_cast<size_t>(a)];
    return controller.update(input).diagnostics.beta_min;
  };
  std::array<const kin::Chain*, 2> chains{&model.arms[0].chain, &model.arms[1].chain};
  std::array<double, 2> reach{};
  std::array<Eigen::VectorXd, 2> middle;
  for (int a = 0; a < 2; ++a) {
    reach[a] = chains[a]->dof() > 0 ? reachOf(*chains[a]) : 0.0;
    middle[a] = configured[a] ? *configured[a] : middleOfRanges(*chains[a]);
  }

  // A candidate's badness: 0 when it passes every test; the in-front tests weigh more than
  // how far the tools are apart; nullopt when it is singular or repels.
  struct Judged {
    double badness = 0;
    bool in_front = false;
    double beta = 0;
  };
  std::array<kin::ChainPose, 2> pose{kin::ChainPose(chains[0]->dof()), kin::ChainPose(chains[1]->dof())};
  auto judge = [&](const std::array<Eigen::VectorXd, 2>& q, double radius) -> std::optional<Judged> {
    Judged j;
    j.in_front = true;
    for (int a = 0; a < 2; ++a) {
      chains[a]->forward(q[a], pose[a]);
      if (configured[a]) continue;
      const ArmCheck check = checkArm(*chains[a], pose[a], reach[a]);
      if (!check.regular) return std::nullopt;
      j.in_front = j.in_front && check.in_front;
    }
    j.beta = betaAt(q);
    if (!(j.beta >= 1)) return std::nullopt;
    // Facing each other: the tools nearer each other than the shoulders are, so that the
    // arms' workspaces meet where the scenarios happen.
    double apart = 0.0;
    if (!one_arm) {
      const double tools = (pose[0].tip.translation() - pose[1].tip.translation()).norm();
      const double shoulders = std::max(1e-3, (pose[0].origins.col(0) - pose[1].origins.col(0)).norm());
      apart = std::max(0.0, tools / shoulders - 1.0);
    }
    j.in_front = j.in_front && apart == 0;
    j.badness = (j.in_front ? 0.0 : 2.0) + apart + 0.01 * radius;  // near the middle breaks ties
    return j;
  };

  HomeSearch result;
  result.home = middle;
  if (const auto j = judge(middle, 0); j && j->in_front) {
    result.beta_min = j->beta;
    result.in_front = true;
    result.note = "the middle of every joint's range";
    return result;
  }
  // Draws at growing radii around the middle for every arm without a configured home; arms
  // of one kind also try the same joint values (mirror-built arms then stand symmetric).
  const bool same_kind = !configured[0] && !configured[1] && chains[0]->dof() == chains[1]->dof();
  std::mt19937_64 rng(kSeed);
  std::optional<Judged> best;
  std::array<Eigen::VectorXd, 2> best_q = middle;
  double best_radius = 0;
  int first_passing = 0;
  for (int draw = 1; draw <= kMaxDraws && first_passing == 0; ++draw) {
    const double radius = std::min(1.0, 0.05 + 1.5 * draw / kMaxDraws);
    std::array<Eigen::VectorXd, 2> q = middle;
    for (int a = 0; a < 2; ++a)
      if (!configured[a]) q[a] = drawAround(*chains[a], middle[a], radius, rng);
    // The same joint values first: a symmetric home, where the arms are built as mirror images.
    std::vector<std::array<Eigen::VectorXd, 2>> candidates;
    if (same_kind) candidates.push_back({q[0], clampToLimits(*chains[1], q[0])});
    candidates.push_back(q);
    for (const auto& c : candidates) {
      result.draws = draw;
      const auto j = judge(c, radius);
      if (!j || (best && j->badness >= best->badness)) continue;
      best = j;
      best_q = c;
      best_radius = radius;
      if (j->in_front) first_passing = draw;
    }
  }
  char text[240];
  if (!best) {
    result.beta_min = betaAt(middle);
    std::snprintf(text, sizeof text,
                  "searched %d draws: in none was every sphere pair outside its influence with the arms away from "
                  "singularities; kept the middle of the joint ranges (beta %.3g): give simulation.home in a config",
                  kMaxDraws, result.beta_min);
    result.note = text;
    return result;
  }
  result.home = best_q;
  result.beta_min = best->beta;
  result.in_front = best->in_front;
  if (best->in_front)
    std::snprintf(text, sizeof text, "searched: draw %d around the middle of the joint ranges (radius %.2f), beta %.3g",
                  first_passing, best_radius, best->beta);
  else
    std::snprintf(text, sizeof text,
                  "searched %d draws: none had both tools in front (+x) of their shoulders and nearer each other than "
                  "the shoulders; kept the closest to it (beta %.3g): give simulation.home in a config for another",
                  kMaxDraws, best->beta);
  result.note = text;
  return result;
}

}  // namespace sg::sim

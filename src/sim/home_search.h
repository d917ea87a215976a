#pragma once
// A home pose for a robot whose config gives none (issue 16): both arms at rest where the
// controller does not repel (every pair it compares has β ≥ 1: cross-arm, arm–body and, when
// on, intra-arm pairs) and each tool is in front of its shoulder (+x of the root frame,
// REP 103) with the arm away from a singularity.
//
// The middle of every joint's range is tried first (what sphereguard used before, and a
// bent pose for most arms); when it fails, joint vectors are drawn around it at growing
// radii, each arm independently, from a fixed seed, and the first pair that passes is
// taken: the same model gives the same home on every run. If no draw passes, the in-front
// test is dropped, then the draw with the largest β is kept, and the note says so.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "sphereguard/config/control_model.h"

namespace sg::sim {

struct HomeSearch {
  std::array<Eigen::VectorXd, 2> home;
  double beta_min = 0;       // at the chosen home, over the pairs the controller compares
  bool in_front = false;     // both tools in front of their shoulders
  int draws = 0;             // candidate pairs evaluated (0: the middle of the ranges passed)
  std::string note;          // what was found and, when relaxed, which test was dropped
};

// `configured[a]`: the home the config gives arm a (kept as it is), or nullopt to search.
HomeSearch searchHomePose(const config::ControlModel& model, const std::array<std::optional<Eigen::VectorXd>, 2>& configured);

}  // namespace sg::sim

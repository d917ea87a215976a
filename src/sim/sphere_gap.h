#pragma once
// The sphere model's own view of the two arms, computed independently of the runtime:
// the smallest sphere gap ‖p_i−p_j‖−r_i−r_j and the smallest sensitivity index β (DESIGN
// 2.3) over the first arm's spheres × the second arm's spheres. A one-arm robot (second
// arm the placeholder) is seen against itself: its spheres × the body spheres, and pairs of
// its own spheres at least two joints apart (β only over the pairs its controller compares).
#include <limits>
#include <set>
#include <string>
#include <utility>

#include "sphereguard/config/control_model.h"
#include "sphereguard/kinematics/chain.h"

namespace sg::sim {

struct SphereGap {
  double gap = std::numeric_limits<double>::infinity();   // over all pairs (the audit's number)
  double beta_min = std::numeric_limits<double>::infinity();  // over pairs the controller compares
  // The pair of the smallest gap: spheres of arms 0 and 1; one arm: sphere_a of the arm and
  // sphere_b of the arm too, or body sphere −1 − sphere_b.
  int sphere_a = -1, sphere_b = -1;
};

class SphereGapEvaluator {
 public:
  explicit SphereGapEvaluator(const config::ControlModel& model);
  SphereGap evaluate(const kin::ChainPose& arm0, const kin::ChainPose& arm1) const;
  // The smallest sphere gap between arm `arm` (at `pose`) and the static body spheres, over
  // the pairs not ignored (+inf without body spheres).
  double bodyGap(int arm, const kin::ChainPose& pose) const;

 private:
  SphereGap evaluateOneArm(const kin::ChainPose& pose) const;

  const config::ControlModel* model_;
  std::set<std::pair<std::string, std::string>> ignored_;  // both orders
};

}  // namespace sg::sim

#pragma once
// A control model's arm spheres placed in the root frame at given joint positions, and the
// pair of the two arms whose sensitivity index β is smallest: what the snapshots and the 3D
// viewer's replay draw.
#include <Eigen/Core>
#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sphereguard/config/control_model.h"

namespace sg::report {

struct ArmSpheres {
  std::vector<Eigen::Vector3d> centers;  // root frame
  std::vector<double> radii, margins;
  std::vector<std::string> links;
};

// The arm's spheres at `q` (at the zero pose when q has the wrong size).
ArmSpheres placeSpheres(const config::ArmModel& arm, const Eigen::VectorXd& q);

// Joint name → position of both arms' chains at `q` (per arm; entries past a vector's end are
// left out), as robot-tree poses (linkPoses) take them.
std::map<std::string, double> armJointValues(const config::ControlModel& model, const std::array<Eigen::VectorXd, 2>& q);

// Ignored link pairs of the model, both orders.
std::set<std::pair<std::string, std::string>> ignoredLinkPairs(const config::ControlModel& model);

struct SpherePair {
  int a = -1, b = -1;  // indices into the first and second arm's spheres; −1 when none
  double beta = std::numeric_limits<double>::infinity();
};

// The non-ignored pair of smallest β = (‖p_a − p_b‖ − r_a − r_b) / (m_a + m_b).
SpherePair closestSpherePair(const ArmSpheres& first, const ArmSpheres& second,
                             const std::set<std::pair<std::string, std::string>>& ignored);

}  // namespace sg::report

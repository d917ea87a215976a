#include "sphereguard/runtime/formulas.h"

#include <algorithm>
#include <cmath>

namespace sg::runtime {

double sensitivityIndex(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j, double r_i, double r_j, double m_i,
                        double m_j) {
  return ((p_i - p_j).norm() - r_i - r_j) / (m_i + m_j);
}

double repulsiveSpeed(double beta_min, double v_max, double alpha) {
  if (!(beta_min < 1.0)) return 0.0;
  return v_max / (1.0 + std::exp((2.0 * beta_min - 1.0) * alpha));
}

Eigen::Vector3d repulsionDirection(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j,
                                   const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d difference = p_i - p_j;
  const double length = difference.norm();
  // Below a nanometre the direction is numerical noise; any fixed direction is as good.
  if (!(length > 1e-9)) return fallback;
  return difference / length;
}

double projectionAngle(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear) {
  const double a = repulsion_linear.norm();
  const double b = planned_linear.norm();
  if (!(a > 0.0) || !(b > 0.0)) return 0.0;
  const double cosine = std::clamp(repulsion_linear.dot(planned_linear) / (a * b), -1.0, 1.0);
  return std::acos(cosine);
}

double projectionScale(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear) {
  return 1.0 + repulsion_linear.dot(planned_linear) / planned_linear.squaredNorm();
}

double boundedProjectionScale(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear,
                              double limit) {
  const double speed2 = planned_linear.squaredNorm();
  if (!(speed2 > 0.0)) return 1.0;
  return std::clamp(1.0 + repulsion_linear.dot(planned_linear) / speed2, -limit, limit);
}

double projectionBlend(double planned_speed, double blend_speed) {
  const double t = std::clamp(planned_speed / blend_speed, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Twist projectedTwist(const Twist& plan, double s) {
  Twist twist;
  twist.head<3>() = s * plan.head<3>();
  twist.tail<3>() = std::clamp(s, -1.0, 1.0) * plan.tail<3>();
  return twist;
}

}  // namespace sg::runtime

#include "sphereguard/runtime/joint_limits.h"

#include <algorithm>
#include <cmath>

namespace sg::runtime {

double scaleToVelocityLimits(JointVector& qdot, const JointVector& max_velocity) {
  double factor = 1.0;
  for (Eigen::Index k = 0; k < qdot.size(); ++k) {
    const double speed = std::abs(qdot[k]);
    if (speed > max_velocity[k]) factor = std::min(factor, max_velocity[k] / speed);
  }
  if (factor < 1.0) qdot *= factor;
  return factor;
}

double stoppableSpeed(double room, double acceleration, double dt) {
  if (!(room > 0.0)) return 0.0;
  if (!std::isfinite(acceleration)) return room / dt;
  // v·dt + v²/(2a) = room, the positive root.
  return acceleration * (std::sqrt(dt * dt + 2.0 * room / acceleration) - dt);
}

void velocityBox(const JointVector& q, const JointVector& previous, const JointVector& lower, const JointVector& upper,
                 const JointVector& max_velocity, const JointVector& max_acceleration, double dt, JointVector& box_lower,
                 JointVector& box_upper) {
  box_lower.resize(q.size());
  box_upper.resize(q.size());
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    const double acceleration = max_acceleration[k];
    double low = std::min(0.0, std::max(-max_velocity[k], -stoppableSpeed(q[k] - lower[k], acceleration, dt)));
    double high = std::max(0.0, std::min(max_velocity[k], stoppableSpeed(upper[k] - q[k], acceleration, dt)));
    if (std::isfinite(acceleration)) {
      const double step = acceleration * dt;
      const double reachable_low = previous[k] - step;
      const double reachable_high = previous[k] + step;
      if (reachable_high < low) {
        low = high = reachable_high;
      } else if (reachable_low > high) {
        low = high = reachable_low;
      } else {
        low = std::max(low, reachable_low);
        high = std::min(high, reachable_high);
      }
    }
    box_lower[k] = low;
    box_upper[k] = high;
  }
}

double proportionalStopTime(const JointVector& previous, const JointVector& max_acceleration) {
  double time = 0.0;
  for (Eigen::Index k = 0; k < previous.size(); ++k)
    if (std::isfinite(max_acceleration[k])) time = std::max(time, std::abs(previous[k]) / max_acceleration[k]);
  return time;
}

void brakingCommand(const JointVector& previous, double stop_time, double dt, JointVector& command) {
  command.resize(previous.size());
  if (stop_time <= dt)
    command.setZero();
  else
    command = previous * (1.0 - dt / stop_time);
}

void clampToBox(JointVector& qdot, const JointVector& box_lower, const JointVector& box_upper) {
  qdot = qdot.cwiseMax(box_lower).cwiseMin(box_upper);
}

}  // namespace sg::runtime

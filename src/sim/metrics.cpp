#include "sphereguard/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sphereguard/config/control_model.h"

namespace sg::sim {

RunMetrics computeMetrics(const Trace& trace, const MetricsParameters& parameters) {
  RunMetrics m;
  m.scenario = trace.scenario;
  m.controller = trace.controller;
  const auto& samples = trace.samples;
  m.ticks = static_cast<int>(samples.size());
  if (samples.empty()) return m;
  m.duration = samples.back().t - samples.front().t;
  const double dt = trace.dt;
  bool touching = false;
  for (const auto& s : samples) {
    const bool now = s.true_distance <= 0;
    if (now) ++m.collision_ticks;
    if (now && !touching) ++m.collision_events;
    touching = now;
    m.min_distance = std::min(m.min_distance, s.true_distance);
    m.min_sphere_gap = std::min(m.min_sphere_gap, s.sphere_gap);
    if (!std::isnan(s.beta_min)) m.min_beta = std::min(m.min_beta, s.beta_min);
  }
  const int window = std::max(1, static_cast<int>(std::lround(parameters.stall_window / dt)));
  for (int a = 0; a < 2; ++a) {
    ArmMetrics& arm = m.arms[a];
    arm.placeholder = trace.arm_names[a] == config::kPlaceholderArmName;
    arm.final_error = samples.back().target_error[a];
    arm.reached = arm.final_error < parameters.tolerance;
    int last_sign = 0;
    bool stalled = false;
    double jerk_sum = 0;
    int jerk_count = 0;
    for (size_t t = 0; t < samples.size(); ++t) {
      const double error = samples[t].target_error[a];
      if (std::isnan(arm.time_to_target) && error < parameters.tolerance) arm.time_to_target = samples[t].t;
      if (t + 1 < samples.size()) {
        arm.path_length += (samples[t + 1].ee[a] - samples[t].ee[a]).norm();
        const double progress = (error - samples[t + 1].target_error[a]) / dt;
        if (std::abs(progress) > parameters.oscillation_threshold && error >= parameters.tolerance) {
          const int sign = progress > 0 ? 1 : -1;
          if (last_sign != 0 && sign != last_sign) ++arm.oscillations;
          last_sign = sign;
        }
      }
      if (t + 3 < samples.size()) {
        const Eigen::Vector3d jerk =
            (samples[t + 3].ee[a] - 3 * samples[t + 2].ee[a] + 3 * samples[t + 1].ee[a] - samples[t].ee[a]) /
            (dt * dt * dt);
        jerk_sum += jerk.squaredNorm();
        ++jerk_count;
      }
      // Stalled: away from the target during the whole window and less than
      // stall_progress closer at its end than at its start.
      bool now_stalled = false;
      if (t >= static_cast<size_t>(window)) {
        const size_t start = t - static_cast<size_t>(window);
        bool away = true;
        for (size_t k = start; k <= t && away; ++k) away = samples[k].target_error[a] >= parameters.tolerance;
        now_stalled = away && samples[start].target_error[a] - error < parameters.stall_progress;
      }
      if (now_stalled && !stalled) ++arm.stalls;
      stalled = now_stalled;
    }
    arm.rms_jerk = jerk_count > 0 ? std::sqrt(jerk_sum / jerk_count) : 0.0;

    // Commanded accelerations: every sample but the last one, which is the recorded end state.
    const Eigen::VectorXd& limits = trace.max_acceleration[static_cast<size_t>(a)];
    const bool limited = limits.size() > 0;
    if (limited) arm.max_acceleration_ratio = 0;
    Eigen::VectorXd previous;
    for (size_t t = 0; t + 1 < samples.size(); ++t) {
      const Eigen::VectorXd& qdot = samples[t].qdot[static_cast<size_t>(a)];
      if (previous.size() != qdot.size()) previous = Eigen::VectorXd::Zero(qdot.size());
      bool over = false;
      for (Eigen::Index k = 0; k < qdot.size(); ++k) {
        const double acceleration = std::abs(qdot[k] - previous[k]) / dt;
        arm.max_acceleration = std::max(arm.max_acceleration, acceleration);
        if (limited && k < limits.size() && limits[k] > 0) {
          const double ratio = acceleration / limits[k];
          arm.max_acceleration_ratio = std::max(arm.max_acceleration_ratio, ratio);
          over = over || ratio > 1.0 + 1e-9;
        }
      }
      arm.acceleration_violations += over;
      previous = qdot;
    }
  }
  m.success = m.arms[0].reached && m.arms[1].reached && m.collision_ticks == 0;
  if (m.arms[0].reached && m.arms[1].reached && !std::isnan(m.arms[0].time_to_target) &&
      !std::isnan(m.arms[1].time_to_target))
    m.time_to_target = std::max(m.arms[0].time_to_target, m.arms[1].time_to_target);
  return m;
}

int runReversals(const RunMetrics& m) { return std::max(m.arms[0].oscillations, m.arms[1].oscillations); }

double runJerk(const RunMetrics& m) { return std::max(m.arms[0].rms_jerk, m.arms[1].rms_jerk); }

std::string formatRunMetrics(const RunMetrics& m) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(4);
  out << "scenario " << m.scenario << ", controller " << m.controller << ": " << m.ticks << " ticks, "
      << m.duration << " s\n";
  out << "  collisions: " << m.collision_events << " events, " << m.collision_ticks << " ticks\n";
  out << "  min true distance: " << m.min_distance << " m, min sphere gap: " << m.min_sphere_gap
      << " m, min beta: " << m.min_beta << "\n";
  for (int a = 0; a < 2; ++a) {
    const ArmMetrics& arm = m.arms[a];
    if (arm.placeholder) continue;
    out << "  arm " << a << ": " << (arm.reached ? "reached" : "NOT reached") << ", final error " << arm.final_error
        << " m, time to target " << arm.time_to_target << " s, path " << arm.path_length << " m, oscillations "
        << arm.oscillations << ", stalls " << arm.stalls << ", rms jerk " << arm.rms_jerk << " m/s^3, max joint acceleration "
        << arm.max_acceleration;
    if (!std::isnan(arm.max_acceleration_ratio))
      out << " (" << arm.max_acceleration_ratio << " of its limit, " << arm.acceleration_violations << " ticks above)";
    out << "\n";
  }
  out << "  success: " << (m.success ? "yes" : "no") << "\n";
  return out.str();
}

}  // namespace sg::sim

#pragma once
// What one run is judged on, computed from its trace: collisions of the real meshes,
// clearance, whether each arm reached its target and how (time, path, oscillation, stalls,
// jerk).
#include <array>
#include <limits>
#include <string>

#include "sphereguard/sim/trace.h"

namespace sg::sim {

struct MetricsParameters {
  double tolerance = 0.01;               // [m] reached when the final error is below this
  double oscillation_threshold = 0.005;  // [m/s] progress speeds below this are not a direction
  double stall_window = 2.0;             // [s] no progress for this long ...
  double stall_progress = 0.01;          // [m] ... meaning the error shrank less than this
};

struct ArmMetrics {
  // A one-arm robot's placeholder (config::kPlaceholderArmName): always "reached", and not
  // an arm that averages over arms count.
  bool placeholder = false;
  bool reached = false;
  double final_error = 0;                                       // [m]
  double time_to_target = std::numeric_limits<double>::quiet_NaN();  // [s] first within tolerance
  double path_length = 0;                                       // [m] of the end effector
  // Sign changes of the progress speed −d‖target − ee‖/dt, ignoring speeds below the
  // threshold: every time the arm turns from approaching to retreating or back.
  int oscillations = 0;
  int stalls = 0;                 // stall episodes: away from the target, no progress for stall_window
  double rms_jerk = 0;            // [m/s³] of the end effector (third finite difference)
  // The commanded joint accelerations (q̇_t − q̇_{t−1})/dt, from rest at the first tick, over
  // the commanded ticks: the largest [rad/s², m/s²], the largest as a fraction of its joint's
  // limit (NaN without limits), and the ticks with a joint above its limit.
  double max_acceleration = 0;
  double max_acceleration_ratio = std::numeric_limits<double>::quiet_NaN();
  int acceleration_violations = 0;
};

struct RunMetrics {
  std::string scenario;
  std::string controller;
  int ticks = 0;
  double duration = 0;                                          // [s] simulated
  int collision_ticks = 0;                                      // ticks with true distance <= 0
  int collision_events = 0;                                     // free → touching transitions
  double min_distance = std::numeric_limits<double>::infinity();  // [m] true mesh distance
  double min_sphere_gap = std::numeric_limits<double>::infinity();
  double min_beta = std::numeric_limits<double>::infinity();
  std::array<ArmMetrics, 2> arms;
  bool success = false;                                         // both reached, no collision
  // Slowest arm's time to target when both reached, NaN otherwise.
  double time_to_target = std::numeric_limits<double>::quiet_NaN();
};

RunMetrics computeMetrics(const Trace& trace, const MetricsParameters& parameters = {});

// A run's direction reversals: the most of either arm (ArmMetrics::oscillations).
int runReversals(const RunMetrics& metrics);
// A run's rms jerk: the worse arm's.
double runJerk(const RunMetrics& metrics);

// Multi-line human-readable summary of one run.
std::string formatRunMetrics(const RunMetrics& metrics);

}  // namespace sg::sim

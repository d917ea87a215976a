#pragma once
// The per-tick record of one simulated run: what the CSV holds and what the report plots.
// Arm 0 is the model's first arm ("left"), arm 1 its second ("right").
#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "sphereguard/runtime/controller_io.h"

namespace sg::sim {

inline constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

struct TraceSample {
  double t = 0;                                    // [s] time at the start of the tick
  std::array<Eigen::VectorXd, 2> q;                // joint positions per arm
  std::array<Eigen::VectorXd, 2> qdot;             // joint velocities commanded this tick (after limits)
  std::array<Eigen::Vector3d, 2> ee;               // end-effector positions, root frame
  std::array<double, 2> target_error{};            // [m] ‖target − ee‖
  std::array<double, 2> planned_speed{};           // [m/s] ‖v_o‖ of the planner's twist
  std::array<double, 2> commanded_speed{};         // [m/s] ‖J_e,lin q̇‖ of the command sent
  std::array<double, 2> scale{kNotApplicable, kNotApplicable};  // s of DESIGN 2.6 (paper/guarded only)
  double beta_min = std::numeric_limits<double>::infinity();    // min β over left×right sphere pairs
  double repulsive_speed = kNotApplicable;         // [m/s] v of DESIGN 2.4 (paper/guarded only)
  double gamma = kNotApplicable;                   // [rad] γ of DESIGN 2.6 (paper/guarded only)
  double true_distance = std::numeric_limits<double>::infinity();  // [m] mesh ground truth, 0 = touching
  double sphere_gap = std::numeric_limits<double>::infinity();     // [m] min ‖p_i−p_j‖−r_i−r_j
  runtime::Status status = runtime::Status::Ok;    // what the controller did this tick
  bool final_state = false;                        // the last sample: the state reached, nothing commanded
};

struct Trace {
  std::string scenario;                            // "same_target", "crossing:2", "random:7#3", ...
  std::string controller;                          // "none" | "paper" | "guarded" | "apf"
  std::array<std::string, 2> arm_names;
  std::array<Eigen::Vector3d, 2> targets;          // target positions, root frame
  double dt = 0.02;                                // [s] control period
  // Each arm's joint acceleration limits [rad/s², m/s²] (empty: unknown), for the metrics.
  std::array<Eigen::VectorXd, 2> max_acceleration;
  std::vector<TraceSample> samples;                // one per tick, in time order
};

// The trace as CSV, one row per tick: t, q per arm, EE positions, planned/commanded speeds,
// β_min, true distance, sphere gap, status (runtime::statusName; "end" on the final state)
// (header row names every column).
std::string traceCsv(const Trace& trace);

}  // namespace sg::sim

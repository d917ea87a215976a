#pragma once
// The report's entry points, called by `sphereguard report` and (unless --no-report) by
// `fit` and `validate`: they write the PNGs and REPORT_DIR/index.html, a self-contained
// page (inline CSS, relative image links, metric tables as HTML tables).
//
//   REPORT_DIR/index.html            the page: verdict, provenance, fit section, simulation section
//   REPORT_DIR/viewer.html           the 3D viewer (report/viewer.h), linked from the page
//   REPORT_DIR/fit/robot.png         whole robot at the chosen configuration, all spheres
//   REPORT_DIR/fit/excess_ratio.png  excess ratio per link: ours vs cylinder model vs compared set
//   REPORT_DIR/fit/link_NAME.png     per link: 3 views × (cylinder model, optimized[, compared])
//   REPORT_DIR/sim/SCENARIO_grid.png       β_min / speeds / distances, one column per controller
//   REPORT_DIR/sim/SCENARIO_paths.png      end-effector paths (top, front), one column per controller
//   REPORT_DIR/sim/SCENARIO_CONTROLLER_snapshots.png  both arms at several instants
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/report/provenance.h"
#include "sphereguard/robot/robot_model.h"
#include "sphereguard/sim/trace.h"
#include "sphereguard/sim/validation.h"

namespace sg::report {

struct ReportFiles {
  std::filesystem::path index;                 // REPORT_DIR/index.html
  std::filesystem::path viewer;                // REPORT_DIR/viewer.html; empty when not written (no three.js)
  std::vector<std::filesystem::path> images;   // every PNG written, absolute
};

struct FitReportInput {
  const robot::RobotModel* robot = nullptr;    // required: link meshes
  robot::GeometryKind geometry = robot::GeometryKind::Collision;
  fit::SphereSet spheres;                      // ours, metrics filled (see prepareFitReport)
  std::optional<fit::SphereSet> cylinder;      // the paper's cylinder model of the same links
  std::optional<fit::SphereSet> compare;       // another tool's set, evaluated on the same geometry
  std::string compare_label = "cuRobo";
  std::map<std::string, double> joint_values;  // whole-robot picture configuration (empty: zero)
  std::string configuration_label = "zero configuration";
  std::string title;                           // page title; default "ROBOT sphere model"
  int threads = 0;                             // link figures in parallel (0: hardware)
  Provenance provenance;
};

// Evaluates `ours` (when its metrics are missing) and `compare` on the robot's geometry and
// builds the cylinder model with each link's sphere count of `ours` — everything
// writeFitReport shows. `seed` fixes the evaluation samples.
FitReportInput prepareFitReport(const robot::RobotModel& robot, robot::GeometryKind geometry, fit::SphereSet ours,
                                std::optional<fit::SphereSet> compare, const std::string& compare_label,
                                uint64_t seed = 1, int threads = 0);

// Writes REPORT_DIR/fit/*.png and the fit section, then REPORT_DIR/index.html. Throws
// sg::Error(Io) when a file cannot be written.
ReportFiles writeFitReport(const FitReportInput& input, const std::filesystem::path& report_dir);

struct SimReportInput {
  const config::ControlModel* model = nullptr;  // required: chains and spheres (snapshots)
  const robot::RobotModel* robot = nullptr;     // optional: meshes in the snapshots
  robot::GeometryKind geometry = robot::GeometryKind::Collision;
  std::vector<sim::Trace> traces;               // any scenarios × controllers; grouped by scenario
  std::string title;                            // page title when no fit section exists
  int snapshots = 5;
  // A validation batch (optional): its smoothness table and reversal histogram.
  const sim::ValidationResult* validation = nullptr;
  Provenance provenance;
};

// Writes REPORT_DIR/sim/*.png and the simulation section, then REPORT_DIR/index.html
// (keeping a fit section written before).
ReportFiles writeSimReport(const SimReportInput& input, const std::filesystem::path& report_dir);

}  // namespace sg::report

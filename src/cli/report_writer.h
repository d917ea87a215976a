#pragma once
// The report as the commands write it: `report` and `fit` (the fit section), `validate`,
// `sim` and `tune` (the simulation and tuning sections), all into OUT/report/.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fit/sphere_set.h"
#include "report/report.h"
#include "robot/robot_config.h"
#include "robot/robot_model.h"
#include "sim/scenario.h"
#include "sim/sim_controller.h"
#include "sim/sim_setup.h"
#include "sim/simulator.h"

namespace sg::cli {

struct FitReportRequest {
  const robot::RobotModel* model = nullptr;
  const robot::RobotConfig* config = nullptr;  // optional: title, home pose of the robot picture
  robot::GeometryKind geometry = robot::GeometryKind::Collision;
  fit::SphereSet ours;
  std::optional<fit::SphereSet> compare;
  std::string compare_label;
  std::string pose = "auto";                   // auto (home if the config has one) | zero | home
  uint64_t seed = 1;
  int threads = 0;
  std::filesystem::path out;                   // the report goes to OUT/report/
  std::filesystem::path spheres;               // the file `ours` was read from ("" for fit)
  std::vector<std::string> warnings;           // the command's own warnings, for the provenance block
};

report::ReportFiles writeFitReportFor(const FitReportRequest& request);

// The provenance of a simulation run on `setup`, read from `spheres` (seed "" when none).
report::Provenance simProvenance(const sim::SimSetup& setup, const std::filesystem::path& spheres,
                                 const std::string& seed);

// Simulates `scenarios` with every controller in `controllers`, keeping the traces (two
// threads), and writes the simulation section into OUT/report/ (with a validation batch's
// summary and smoothness when `validation` is given).
report::ReportFiles writeSimReportFor(const sim::SimSetup& setup, const std::vector<sim::Scenario>& scenarios,
                                      const std::vector<sim::ControllerKind>& controllers,
                                      const sim::SimulationOptions& options, const std::filesystem::path& out,
                                      const sim::ValidationResult* validation, const report::Provenance& provenance);

// The default report folder of a command that read `spheres`: the folder it is in.
std::filesystem::path defaultReportOut(const std::filesystem::path& spheres);

}  // namespace sg::cli

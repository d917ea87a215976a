#pragma once
// The report as the commands ask for it: the fit section of a sphere set on a robot (its
// picture pose, title and provenance filled in), and the simulation section of scenarios run
// with each controller, into OUT/report/. The caller gives the run's provenance (the
// command line, the build, the date); these add the inputs.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/report/provenance.h"
#include "sphereguard/report/report.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"
#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/sim_controller.h"
#include "sphereguard/sim/sim_setup.h"
#include "sphereguard/sim/simulator.h"

namespace sg::report {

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
  Provenance provenance;                       // the run's: command line, version, date
};

ReportFiles writeFitReportFor(const FitReportRequest& request);

// The run's provenance `run` completed for a simulation on `setup`, read from `spheres`
// (seed "" when none).
Provenance simProvenance(Provenance run, const sim::SimSetup& setup, const std::filesystem::path& spheres,
                         const std::string& seed);

// Simulates `scenarios` with every controller in `controllers`, keeping the traces (two
// threads), and writes the simulation section into OUT/report/ (with a validation batch's
// summary and smoothness when `validation` is given).
ReportFiles writeSimReportFor(const sim::SimSetup& setup, const std::vector<sim::Scenario>& scenarios,
                              const std::vector<sim::ControllerKind>& controllers, const sim::SimulationOptions& options,
                              const std::filesystem::path& out,
                              const sim::ValidationResult* validation, const Provenance& provenance);

// The default report folder of a command that read `spheres`: the folder it is in.
std::filesystem::path defaultReportOut(const std::filesystem::path& spheres);

// The URDF's path and SHA-256 (hash "" when the file cannot be read).
void addUrdf(Provenance& provenance, const std::filesystem::path& urdf);

// The warnings a sphere set carries: links whose inside tests used the convex hull, links
// left without spheres, and the fit's notes.
std::vector<std::string> sphereSetWarnings(const fit::SphereSet& spheres);

}  // namespace sg::report

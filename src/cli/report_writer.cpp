#include "cli/report_writer.h"

#include <iostream>
#include <map>

#include "cli/provenance.h"
#include "common/error.h"
#include "common/parallel_for.h"
#include "report/viewer.h"
#include "sim/simulation_config.h"

namespace sg::cli {
namespace {

// The configuration of the whole-robot picture: the config's simulation home pose when
// there is one (and the pose is not "zero"), else all joints at zero.
std::map<std::string, double> pictureJoints(const FitReportRequest& request, std::string& label) {
  label = "zero configuration";
  const robot::RobotConfig* config = request.config;
  if (request.pose == "zero" || config == nullptr) {
    if (request.pose == "home" && config == nullptr)
      throw Error(ErrorKind::Usage, "--pose", "home", "needs --config with a simulation.home pose");
    return {};
  }
  const sim::SimulationConfig simulation = sim::parseSimulationConfig(config->simulation_yaml, config->file.string());
  std::map<std::string, double> joints;
  for (const auto& arm : config->arms) {
    const auto home = simulation.home.find(arm.name);
    if (home == simulation.home.end()) continue;
    const kin::Chain chain = request.model->chain(arm.base, arm.tip, arm.tool);
    if (static_cast<int>(home->second.size()) != chain.dof())
      throw Error(ErrorKind::RobotConfig, config->file.string(), "simulation.home." + arm.name,
                  "has " + std::to_string(home->second.size()) + " values, the arm has " + std::to_string(chain.dof()) +
                      " joints");
    for (int j = 0; j < chain.dof(); ++j) joints[chain.joints()[static_cast<size_t>(j)].name] = home->second[static_cast<size_t>(j)];
  }
  if (joints.empty()) {
    if (request.pose == "home")
      throw Error(ErrorKind::Usage, "--pose", "home", config->file.string() + " has no simulation.home pose");
    return {};
  }
  label = "home configuration";
  return joints;
}

void printReportFiles(const report::ReportFiles& files) {
  std::cout << "report: wrote " << files.images.size() << " images and " << files.index.string() << "\n";
  if (!files.viewer.empty())
    std::cout << "report: 3D viewer " << files.viewer.string() << "\n";
  else
    std::cerr << "warning: report: no 3D viewer: " << report::viewerUnavailableReason() << "\n";
}

}  // namespace

report::ReportFiles writeFitReportFor(const FitReportRequest& request) {
  if (request.model == nullptr) throw Error(ErrorKind::Internal, "writeFitReportFor: no robot model");
  std::cout << "report: evaluating the sphere sets on " << request.model->name() << "'s "
            << robot::geometryKindName(request.geometry) << " geometry..." << std::endl;
  report::FitReportInput input = report::prepareFitReport(*request.model, request.geometry, request.ours,
                                                          request.compare, request.compare_label, request.seed,
                                                          request.threads);
  input.joint_values = pictureJoints(request, input.configuration_label);
  if (request.config != nullptr && !request.config->robot.empty()) input.title = request.config->robot + " sphere model";
  report::Provenance& provenance = input.provenance;
  provenance = runProvenance();
  addUrdf(provenance, request.model->urdfPath());
  provenance.seed = std::to_string(request.seed);
  provenance.spheres = request.spheres.string();
  if (request.config != nullptr) provenance.config = request.config->file.string();
  if (const auto& record = input.spheres.robot) {
    if (provenance.config.empty()) provenance.config = record->config;
    for (const auto& arm : record->arms)
      provenance.arms.push_back(arm.name + ": " + arm.base + " → " + arm.tip + (arm.tool.empty() ? "" : " (tool " + arm.tool + ")"));
    provenance.arms_proposed = record->config.empty();
  }
  provenance.warnings = request.warnings;
  for (auto& w : sphereSetWarnings(input.spheres)) provenance.warnings.push_back(std::move(w));
  const report::ReportFiles files = report::writeFitReport(input, request.out / "report");
  printReportFiles(files);
  return files;
}

report::Provenance simProvenance(const sim::SimSetup& setup, const std::filesystem::path& spheres,
                                 const std::string& seed) {
  report::Provenance provenance = runProvenance();
  addUrdf(provenance, setup.robot.urdfPath());
  provenance.seed = seed;
  provenance.spheres = spheres.string();
  if (setup.robot_config) provenance.config = setup.robot_config->file.string();
  for (const auto& arm : setup.model.arms)
    provenance.arms.push_back(arm.name + ": " + arm.chain.baseLink() + " → " + arm.chain.tipLink());
  return provenance;
}

report::ReportFiles writeSimReportFor(const sim::SimSetup& setup, const std::vector<sim::Scenario>& scenarios,
                                      const std::vector<sim::ControllerKind>& controllers,
                                      const sim::SimulationOptions& options, const std::filesystem::path& out,
                                      const sim::ValidationResult* validation, const report::Provenance& provenance) {
  const sim::Simulator simulator(setup.model, setup.truth.get());
  std::vector<sim::Trace> traces(scenarios.size() * controllers.size());
  // Two workers over the runs; each run is independent and deterministic.
  parallelFor(traces.size(), 2, [&](size_t job) {
    auto controller = sim::makeController(controllers[job % controllers.size()], setup.model);
    traces[job] = simulator.run(scenarios[job / controllers.size()], *controller, options).trace;
  });

  report::SimReportInput input;
  input.model = &setup.model;
  input.robot = &setup.robot;
  input.geometry = setup.geometry;
  input.traces = std::move(traces);
  input.title = setup.model.robot_name + " simulation";
  input.validation = validation;
  input.provenance = provenance;
  const report::ReportFiles files = report::writeSimReport(input, out / "report");
  printReportFiles(files);
  return files;
}

std::filesystem::path defaultReportOut(const std::filesystem::path& spheres) {
  const std::filesystem::path parent = spheres.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

}  // namespace sg::cli

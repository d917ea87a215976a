#include "cli/report_writer.h"

#include <array>
#include <exception>
#include <iostream>
#include <map>
#include <thread>

#include "common/error.h"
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
  const report::ReportFiles files = report::writeFitReport(input, request.out / "report");
  std::cout << "report: wrote " << files.images.size() << " images and " << files.index.string() << "\n";
  return files;
}

report::ReportFiles writeSimReportFor(const sim::SimSetup& setup, const std::vector<sim::Scenario>& scenarios,
                                      const std::vector<sim::ControllerKind>& controllers,
                                      const sim::SimulationOptions& options, const std::filesystem::path& out,
                                      const sim::ValidationResult* validation) {
  const sim::Simulator simulator(setup.model, setup.truth.get());
  std::vector<sim::Trace> traces(scenarios.size() * controllers.size());
  // Two workers over the runs; each run is independent and deterministic.
  auto work = [&](size_t first) {
    for (size_t job = first; job < traces.size(); job += 2) {
      auto controller = sim::makeController(controllers[job % controllers.size()], setup.model);
      traces[job] = simulator.run(scenarios[job / controllers.size()], *controller, options).trace;
    }
  };
  std::array<std::exception_ptr, 2> failures;
  auto guarded = [&](size_t first) {
    try {
      work(first);
    } catch (...) {
      failures[first] = std::current_exception();
    }
  };
  std::thread second(guarded, 1);
  guarded(0);
  second.join();
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);

  report::SimReportInput input;
  input.model = &setup.model;
  input.robot = &setup.robot;
  input.geometry = setup.geometry;
  input.traces = std::move(traces);
  input.title = setup.model.robot_name + " simulation";
  input.validation = validation;
  const report::ReportFiles files = report::writeSimReport(input, out / "report");
  std::cout << "report: wrote " << files.images.size() << " images and " << files.index.string() << "\n";
  return files;
}

std::filesystem::path defaultReportOut(const std::filesystem::path& spheres) {
  const std::filesystem::path parent = spheres.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

}  // namespace sg::cli

#include "sphereguard/report/report_requests.h"

#include <map>
#include <utility>

#include "sphereguard/common/error.h"
#include "sphereguard/common/sha256.h"
#include "sphereguard/common/parallel_for.h"
#include "sphereguard/sim/simulation_config.h"

namespace sg::report {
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

ReportFiles writeFitReportFor(const FitReportRequest& request) {
  if (request.model == nullptr) throw Error(ErrorKind::Internal, "writeFitReportFor: no robot model");
  FitReportInput input = prepareFitReport(*request.model, request.geometry, request.ours,
                                                          request.compare, request.compare_label, request.seed,
                                                          request.threads);
  input.joint_values = pictureJoints(request, input.configuration_label);
  if (request.config != nullptr && !request.config->robot.empty()) input.title = request.config->robot + " sphere model";
  Provenance& provenance = input.provenance;
  provenance = request.provenance;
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
  return writeFitReport(input, request.out / "report");
}

Provenance simProvenance(Provenance run, const sim::SimSetup& setup, const std::filesystem::path& spheres,
                         const std::string& seed) {
  Provenance provenance = std::move(run);
  addUrdf(provenance, setup.robot.urdfPath());
  provenance.seed = seed;
  provenance.spheres = spheres.string();
  if (setup.robot_config) provenance.config = setup.robot_config->file.string();
  for (const auto& arm : setup.model.arms)
    provenance.arms.push_back(arm.name + ": " + arm.chain.baseLink() + " → " + arm.chain.tipLink());
  return provenance;
}

ReportFiles writeSimReportFor(const sim::SimSetup& setup, const std::vector<sim::Scenario>& scenarios,
                              const std::vector<sim::ControllerKind>& controllers, const sim::SimulationOptions& options,
                              const std::filesystem::path& out, const sim::ValidationResult* validation,
                              const Provenance& provenance) {
  const sim::Simulator simulator(setup.model, setup.truth.get());
  std::vector<sim::Trace> traces(scenarios.size() * controllers.size());
  // Two workers over the runs; each run is independent and deterministic.
  parallelFor(traces.size(), 2, [&](size_t job) {
    auto controller = sim::makeController(controllers[job % controllers.size()], setup.model);
    traces[job] = simulator.run(scenarios[job / controllers.size()], *controller, options).trace;
  });

  SimReportInput input;
  input.model = &setup.model;
  input.robot = &setup.robot;
  input.geometry = setup.geometry;
  input.traces = std::move(traces);
  input.title = setup.model.robot_name + " simulation";
  input.validation = validation;
  input.provenance = provenance;
  return writeSimReport(input, out / "report");
}

std::filesystem::path defaultReportOut(const std::filesystem::path& spheres) {
  const std::filesystem::path parent = spheres.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

void addUrdf(Provenance& provenance, const std::filesystem::path& urdf) {
  if (urdf.empty()) return;
  provenance.urdf = std::filesystem::absolute(urdf).lexically_normal().string();
  try {
    provenance.urdf_sha256 = sha256HexOfFile(urdf);
  } catch (const Error&) {
    provenance.urdf_sha256.clear();
  }
}

std::vector<std::string> sphereSetWarnings(const fit::SphereSet& spheres) {
  std::vector<std::string> warnings;
  if (!spheres.note.empty()) warnings.push_back(spheres.note);
  for (const auto& link : spheres.links) {
    if (link.spheres.empty()) warnings.push_back(link.link + ": no spheres");
    if (!link.geometryClosed())
      warnings.push_back(link.link + ": open mesh; inside tests used its convex hull");
    if (!link.note.empty()) warnings.push_back(link.link + ": " + link.note);
  }
  return warnings;
}

}  // namespace sg::report

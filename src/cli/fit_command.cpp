// `sphereguard fit`: fits spheres to both arms (and the body links) of a robot, prints a
// metrics table, writes DIR/spheres.yaml and DIR/metrics.json.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/console.h"
#include "sphereguard/common/parallel_for.h"
#include "sphereguard/fit/fit_plan.h"
#include "sphereguard/fit/metrics_table.h"
#include "sphereguard/fit/robot_fitter.h"
#include "sphereguard/fit/sphere_set_io.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/report/report_requests.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::cli {
namespace {

struct FitCommandOptions {
  std::string urdf, config, out;
  fit::FitRequest fit;
  bool no_report = false;
  std::vector<std::string> package_dirs;
};

fit::FitRequest resolved(fit::FitRequest request) {
  request.threads = workerCount(request.threads);
  return request;
}

void runFit(const FitCommandOptions& cmd) {
  std::optional<robot::RobotConfig> config;
  if (!cmd.config.empty()) config = robot::loadRobotConfig(cmd.config);
  robot::LoadOptions load;
  load.package_dirs = model::parsePackageDirs(cmd.package_dirs);
  const robot::RobotModel model = robot::RobotModel::load(cmd.urdf, load);
  if (config) robot::checkRobotConfigAgainst(*config, model);

  const fit::FitPlan plan = fit::planRobotFit(resolved(cmd.fit), model, config);
  const fit::RobotFitOptions& options = plan.options;
  printWarnings(plan.warnings);
  for (const auto& line : plan.said) std::cout << line << "\n";
  std::cout << "fitting " << robot::geometryKindName(options.geometry) << " geometry, method "
            << fit::fitMethodName(options.method) << fit::describeObjective(options)
            << ", seed " << options.seed << ", " << options.threads
            << " thread(s)\n";
  fit::SphereSet set = fit::fitRobot(model, options, [](const fit::LinkSpheres& link) {
    std::cout << fit::linkProgressLine(link) << std::flush;
  });
  set.robot = model::fitRobotRecord(cmd.urdf, cmd.config, load.package_dirs, plan.arms, options.geometry,
                                    options.body_links, cmd.out);
  std::cout << "\n" << fit::metricsTable(set);
  if (!set.note.empty()) std::cout << "note: " << set.note << "\n";
  fit::writeFitOutputs(cmd.out, set);
  std::cout << "wrote " << (std::filesystem::path(cmd.out) / "spheres.yaml").string() << " and "
            << (std::filesystem::path(cmd.out) / "metrics.json").string() << "\n";
  if (cmd.no_report) return;
  report::FitReportRequest request;
  request.model = &model;
  request.config = config ? &*config : nullptr;
  request.geometry = options.geometry;
  request.ours = set;
  request.seed = options.seed;
  request.threads = options.threads;
  request.out = cmd.out;
  request.warnings = plan.warnings;
  writeAndPrintFitReport(std::move(request));
}

}  // namespace

void registerFitCommand(CLI::App& app) {
  auto options = std::make_shared<FitCommandOptions>();
  auto* cmd = app.add_subcommand("fit", "Fit spheres to the links of both arms (and body links) of a robot");
  cmd->description(
      "Fit a conservative sphere model to every arm link (and body link) of a robot:\n"
      "every surface point of the link's geometry is inside a sphere (certified without\n"
      "sampling), and the volume of the spheres outside the geometry is minimized.\n"
      "Writes DIR/spheres.yaml (link → spheres, in each link's frame), DIR/metrics.json and the\n"
      "report DIR/report/index.html (unless --no-report). spheres.yaml records the URDF (relative to\n"
      "itself, with its SHA-256), the config and the arms: export, validate, sim, audit, tune and\n"
      "report then need only --spheres DIR/spheres.yaml.\n"
      "Without --config the arms are proposed and named from the URDF (inspect shows the evidence),\n"
      "and every other link with geometry is fitted as a body link; with one, every such link is\n"
      "fitted unless the config's exclude_links names it.\n"
      "A fitted link whose mesh file is missing or broken fails the fit (exit 4), and so does a\n"
      "malformed element (NaN or inf origin, no <geometry>, one urdfdom drops) or geometry that is\n"
      "flat or encloses no volume (exit 5); --allow-missing-meshes fits the link without the broken\n"
      "element, with a warning.\n\n"
      "Examples:\n"
      "  sphereguard fit --urdf panda/franka_panda.urdf --out output/panda --spheres-per-link 8\n"
      "  sphereguard fit --urdf baxter.urdf --config configs/baxter.yaml --out output/baxter --mirror");
  cmd->add_option("--urdf", options->urdf, "The robot's URDF")->required()->check(CLI::ExistingFile);
  cmd->add_option("--config", options->config, "Robot config (configs/*.yaml); without it the arms are proposed")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "Output folder")->required();
  cmd->add_option("--method", options->fit.method, "optimized (default) or cylinder (the paper's model)")
      ->check(CLI::IsMember({"optimized", "cylinder"}));
  cmd->add_option("--objective", options->fit.objective,
                  "What the optimized fit minimizes: volume (the excess volume), protrusion (the excess volume,\n"
                  "no sphere more than --max-protrusion proud of the surface) or balanced (default: the excess\n"
                  "volume and the largest protrusion, weighted)")
      ->check(CLI::IsMember({"volume", "protrusion", "balanced"}));
  cmd->add_option("--max-protrusion", options->fit.max_protrusion,
                  "The protrusion cap [m] of every link (protrusion: default 0.3 x each link's cylinder radius;\n"
                  "balanced: default none)");
  cmd->add_option("--spheres-per-arm", options->fit.spheres_per_arm, "Spheres per arm, spread over its links by need (default 10); the body links share as many");
  cmd->add_option("--spheres-per-link", options->fit.spheres_per_link, "The same number of spheres on every link");
  cmd->add_option("--spheres-total", options->fit.spheres_total, "Spheres for the whole robot, spread by need");
  cmd->add_option("--tolerance", options->fit.tolerance, "Per link the fewest spheres whose excess ratio is at most this");
  cmd->add_option("--geometry", options->fit.geometry, "collision (default) or visual")
      ->check(CLI::IsMember({"collision", "visual"}));
  cmd->add_option("--seed", options->fit.seed, "Seed of every sample set (same seed → same spheres.yaml)");
  cmd->add_option("--threads", options->fit.threads, "Worker threads (default: all cores); the result does not depend on it");
  cmd->add_flag("--mirror", options->fit.mirror, "Fit one arm and mirror it onto the other when they are mirror images");
  cmd->add_flag("--allow-missing-meshes", options->fit.allow_missing_meshes,
                "Fit a link whose mesh is missing or unreadable, or whose element is malformed, without it (warns); by default that fails, exit 4 or 5");
  cmd->add_option("--package-dir", options->package_dirs, "Where a ROS package lives: PKG=DIR (repeatable)");
  cmd->add_option("--links", options->fit.links, "Fit only these links (comma-separated)")->delimiter(',');
  cmd->add_flag("--no-report", options->no_report, "Do not draw the report (DIR/report/index.html)");
  cmd->callback([options] { runFit(*options); });
}

}  // namespace sg::cli

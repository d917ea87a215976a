// `sphereguard report`: the pictures a user looks at to trust or reject a sphere model —
// every link in three views with its spheres, the paper's cylinder model beside the fit,
// the whole robot, and (with --compare) another tool's set on the same geometry.
#include <CLI/CLI.hpp>

#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/console.h"
#include "sphereguard/cli/provenance.h"
#include "sphereguard/common/error.h"
#include "sphereguard/fit/sphere_set_io.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/report/report_requests.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::cli {

namespace {

struct ReportOptions {
  std::string spheres;
  std::string urdf;
  std::string config;
  std::string out;
  std::string compare;
  std::string compare_format = "curobo";
  std::string compare_label;
  std::string geometry;
  std::string pose = "auto";  // auto | zero | home
  std::vector<std::string> package_dirs;
  uint64_t seed = 1;
  int threads = 0;
};

void runReport(ReportOptions options) {
  model::RobotSource source{options.urdf, options.config, options.package_dirs, {}};
  std::vector<std::string> record_warnings;
  model::completeFromRecord(options.spheres, source, record_warnings);
  printWarnings(record_warnings);
  options.urdf = source.urdf;
  options.config = source.config;
  options.package_dirs = source.package_dirs;
  std::optional<robot::RobotConfig> config;
  if (!options.config.empty()) config = robot::loadRobotConfig(options.config);
  std::filesystem::path urdf = options.urdf;
  if (urdf.empty() && config && config->urdf) urdf = *config->urdf;
  if (urdf.empty()) throw Error(ErrorKind::Usage, "--urdf", "", "required: the spheres file records none (or give a config with `urdf:`)");

  robot::LoadOptions load;
  load.package_dirs = model::parsePackageDirs(options.package_dirs);
  const robot::RobotModel model = robot::RobotModel::load(urdf, load);
  robot::GeometryKind geometry = config ? config->geometry : robot::GeometryKind::Collision;
  if (!options.geometry.empty()) geometry = robot::parseGeometryKind(options.geometry);

  fit::SphereSet ours = fit::readOurSpheres(options.spheres);
  std::optional<fit::SphereSet> compare;
  std::string compare_label = options.compare_label;
  if (!options.compare.empty()) {
    const fit::SphereSetFormat format = fit::parseSphereSetFormat(options.compare_format);
    compare = fit::readSphereSet(options.compare, format);
    if (compare_label.empty())
      compare_label = options.compare_format == "curobo" ? "cuRobo" : options.compare_format == "xrdf" ? "XRDF" : options.compare_format;
  }

  report::FitReportRequest request;
  request.model = &model;
  request.config = config ? &*config : nullptr;
  request.geometry = geometry;
  request.ours = std::move(ours);
  request.compare = std::move(compare);
  request.compare_label = compare_label;
  request.pose = options.pose;
  request.seed = options.seed;
  request.threads = options.threads;
  request.out = options.out;
  request.spheres = options.spheres;
  writeAndPrintFitReport(std::move(request));
}

}  // namespace

void registerReportCommand(CLI::App& app) {
  auto options = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "Draw the pictures of a sphere model: links, robot, comparison (HTML + PNG)");
  cmd->description(
      "Draw what you look at to trust or reject a sphere model, into OUT/report/:\n"
      "  index.html            one self-contained page (open it in a browser; no network)\n"
      "  fit/robot.png         the whole robot with all spheres (home pose from --config, else zero)\n"
      "  fit/excess_ratio.png  approximation error per link: the fit, the paper's cylinder model, --compare\n"
      "  fit/link_NAME.png     per link: front/side/top views with the spheres, the cylinder model above\n"
      "                        the fit, metrics beside them, the worst uncovered point and the sphere that\n"
      "                        sticks out farthest marked\n"
      "`fit` writes the same report unless --no-report; `validate` adds the simulation section.\n\n"
      "Example:\n"
      "  sphereguard report --spheres output/panda/spheres.yaml --out output/panda \\\n"
      "      --compare panda/curobo_franka.yml --compare-format curobo");
  cmd->add_option("--spheres", options->spheres, "Our spheres.yaml (written by `fit`)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--urdf", options->urdf, "The robot's URDF (default: the one --spheres records, else the config's `urdf:`)")->check(CLI::ExistingFile);
  cmd->add_option("--config", options->config, "Robot config (configs/*.yaml): robot name, geometry, home pose")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "Output folder; the report goes to OUT/report/")->required();
  cmd->add_option("--compare", options->compare, "Another tool's sphere set to draw and measure beside ours")
      ->check(CLI::ExistingFile);
  cmd->add_option("--compare-format", options->compare_format, "Format of --compare: curobo (default), xrdf, urdf, ours")
      ->check(CLI::IsMember({"curobo", "xrdf", "urdf", "ours"}));
  cmd->add_option("--compare-label", options->compare_label, "Name of the compared set in the pictures (default: cuRobo)");
  cmd->add_option("--geometry", options->geometry, "Geometry the spheres must cover: collision (default) or visual")
      ->check(CLI::IsMember({"collision", "visual"}));
  cmd->add_option("--pose", options->pose, "Whole-robot picture configuration: auto (home if the config has one), zero, home")
      ->check(CLI::IsMember({"auto", "zero", "home"}));
  cmd->add_option("--package-dir", options->package_dirs, "Where a ROS package lives: PKG=DIR (repeatable)");
  cmd->add_option("--seed", options->seed, "Seed of the evaluation samples (default 1)");
  cmd->add_option("--threads", options->threads, "Worker threads (default: all cores)");
  cmd->callback([options] { runReport(*options); });
}

}  // namespace sg::cli

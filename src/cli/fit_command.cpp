// `sphereguard fit`: fits spheres to both arms (and the body links) of a robot, prints a
// metrics table, writes DIR/spheres.yaml and DIR/metrics.json.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "cli/control_model_source.h"
#include "cli/report_writer.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/parallel_for.h"
#include "fit/robot_fitter.h"
#include "fit/sphere_set_io.h"
#include "common/sha256.h"
#include "robot/arm_naming.h"
#include "robot/robot_config.h"
#include "robot/robot_model.h"

namespace sg::cli {
namespace {

struct FitCommandOptions {
  std::string urdf, config, out;
  std::string method;  // "" = config's, else optimized
  std::optional<int> spheres_per_arm, spheres_per_link, spheres_total;
  std::optional<double> tolerance;
  std::string geometry;
  std::optional<uint64_t> seed;
  int threads = 0;
  bool mirror = false;
  bool allow_missing_meshes = false;
  bool no_report = false;
  std::vector<std::string> package_dirs;
  std::vector<std::string> links;
};

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string padded(const std::string& s, size_t width) { return s.size() >= width ? s : s + std::string(width - s.size(), ' '); }
std::string rightAligned(const std::string& s, size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

std::string metricsRow(const std::string& name, const fit::Metrics& m, size_t name_width) {
  return padded(name, name_width) + rightAligned(std::to_string(m.n), 4) +
         rightAligned(fixed(100 * m.surface_coverage, 2) + "%", 10) + rightAligned(fixed(1000 * m.gap_max, 3), 9) +
         rightAligned(fixed(1000 * m.certified_gap_bound, 3), 9) + rightAligned(fixed(m.volume_ratio, 3), 8) +
         rightAligned(fixed(m.excess_ratio, 3), 8) + rightAligned(fixed(1000 * m.protrusion_max, 1), 9) +
         rightAligned(fixed(1000 * m.certification_growth, 3), 9) + rightAligned(fixed(m.fit_seconds, 2), 8) + "\n";
}

std::string metricsTable(const fit::SphereSet& set) {
  size_t width = 8;
  for (const auto& l : set.links) width = std::max(width, l.link.size() + 2);
  std::string out = padded("link", width) + rightAligned("n", 4) + rightAligned("coverage", 10) +
                    rightAligned("gap[mm]", 9) + rightAligned("cert[mm]", 9) + rightAligned("vol", 8) +
                    rightAligned("excess", 8) + rightAligned("prot[mm]", 9) + rightAligned("grow[mm]", 9) +
                    rightAligned("time[s]", 8) + "\n";
  for (const auto& l : set.links) out += metricsRow(l.link, l.metrics, width);
  out += metricsRow("total", set.total, width);
  return out;
}

// The fit's outputs. The control-point YAML (config::writeControlYaml of
// cli::buildControlModel) is written by `export`; this is the one place to switch `fit`
// over to writing it as well.
// Each file is atomic, the pair is not: metrics.json goes first and records the SHA-256 of
// the spheres.yaml it belongs to, so a run killed between the two renames leaves new
// metrics beside old spheres, which the readers notice (and ignore, saying so).
void writeFitOutputs(const std::filesystem::path& dir, const fit::SphereSet& set) {
  const std::string spheres_yaml = fit::sphereSetYaml(set);
  writeFileAtomically(dir / "metrics.json", fit::metricsJson(set, spheres_yaml));
  writeFileAtomically(dir / "spheres.yaml", spheres_yaml);
}

// `arms_used`: the arms as the config gives them or as they were proposed (for the record).
fit::RobotFitOptions robotFitOptions(const FitCommandOptions& cmd, const robot::RobotModel& model,
                                     const std::optional<robot::RobotConfig>& config, std::vector<std::string>& said,
                                     std::vector<robot::ArmSpec>& arms_used) {
  fit::RobotFitOptions options;
  options.geometry = config ? config->geometry : robot::GeometryKind::Collision;
  if (!cmd.geometry.empty()) options.geometry = robot::parseGeometryKind(cmd.geometry);

  std::set<std::string> in_arms;
  if (config) {
    arms_used = config->arms;
    for (const auto& arm : config->arms) {
      options.arms.push_back({arm.name, fit::armBodies(model, arm.base, arm.tip)});
      in_arms.insert(options.arms.back().links.begin(), options.arms.back().links.end());
    }
    options.body_links = config->body_links;
    if (!config->fit.links.empty()) {
      // An explicit list: those links only, arm budgets still counted per arm.
      options.body_links.clear();
      const std::set<std::string> wanted(config->fit.links.begin(), config->fit.links.end());
      for (auto& arm : options.arms)
        arm.links.erase(std::remove_if(arm.links.begin(), arm.links.end(), [&](const std::string& l) { return !wanted.count(l); }),
                        arm.links.end());
      for (const auto& l : config->fit.links)
        if (!in_arms.count(l)) options.body_links.push_back(l);
    }
  } else {
    const auto arms = robot::proposeNamedArms(model);
    if (arms.empty())
      throw Error(ErrorKind::Arm, cmd.urdf, "arms", "no chain of >= 6 movable joints found: give --config naming the arms");
    for (const auto& arm : arms) {
      arms_used.push_back(arm.spec);
      options.arms.push_back({arm.spec.name, fit::armBodies(model, arm.spec.base, arm.spec.tip)});
      in_arms.insert(options.arms.back().links.begin(), options.arms.back().links.end());
      said.push_back("arm " + arm.spec.name + ": " + arm.spec.base + " → " + arm.spec.tip +
                     (arm.spec.tool.empty() ? "" : ", tool " + arm.spec.tool) + " (proposed, no --config; " + arm.evidence + ")");
    }
  }
  // Everything else that has geometry is fitted as a body link, unless the config excludes it:
  // a link without spheres is invisible to the controller. A body whose geometry failed to
  // load counts (requireFittableGeometry then says what failed).
  if (!config || config->fit.links.empty()) {
    const std::set<std::string> listed(options.body_links.begin(), options.body_links.end());
    std::set<std::string> excluded;
    if (config) excluded.insert(config->exclude_links.begin(), config->exclude_links.end());
    std::vector<std::string> added, skipped;
    for (const auto& body : fit::bodiesOutsideArms(model, in_arms, options.geometry)) {
      if (listed.count(body)) continue;
      if (excluded.count(body)) {
        skipped.push_back(body);
        continue;
      }
      options.body_links.push_back(body);
      added.push_back(body);
    }
    auto joined = [](const std::vector<std::string>& names) {
      std::string out;
      for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
      return out;
    };
    if (!added.empty())
      said.push_back(std::string("body links (in no arm, with geometry") + (config ? ", not in body_links" : "") +
                     "): " + joined(added));
    if (!skipped.empty()) said.push_back("not fitted (exclude_links in " + config->file.string() + "): " + joined(skipped));
  }
  if (!cmd.links.empty()) {
    const std::set<std::string> wanted(cmd.links.begin(), cmd.links.end());
    for (const auto& l : cmd.links) model.link(l);  // throws for an unknown link
    for (auto& arm : options.arms)
      arm.links.erase(std::remove_if(arm.links.begin(), arm.links.end(), [&](const std::string& l) { return !wanted.count(l); }),
                      arm.links.end());
    std::set<std::string> kept;
    for (const auto& arm : options.arms) kept.insert(arm.links.begin(), arm.links.end());
    options.body_links.clear();
    for (const auto& l : cmd.links)
      if (!kept.count(l)) options.body_links.push_back(l);
  }

  options.method = !cmd.method.empty() ? robot::parseFitMethod(cmd.method)
                   : config                ? config->fit.method
                                           : robot::FitMethod::Optimized;

  const int given = (cmd.spheres_per_arm ? 1 : 0) + (cmd.spheres_per_link ? 1 : 0) + (cmd.spheres_total ? 1 : 0) +
                    (cmd.tolerance ? 1 : 0);
  if (given > 1)
    throw Error(ErrorKind::Usage, "fit", "sphere budget",
                "give at most one of --spheres-per-arm, --spheres-per-link, --spheres-total, --tolerance");
  std::optional<int> per_arm = cmd.spheres_per_arm, per_link = cmd.spheres_per_link, total = cmd.spheres_total;
  std::optional<double> tolerance = cmd.tolerance;
  if (given == 0 && config) {
    per_arm = config->fit.spheres_per_arm;
    per_link = config->fit.spheres_per_link;
    total = config->fit.spheres_total;
    tolerance = config->fit.tolerance;
  }
  if (per_link) {
    options.budget = fit::SphereBudget::PerLink;
    options.count = *per_link;
  } else if (total) {
    options.budget = fit::SphereBudget::Total;
    options.count = *total;
  } else if (tolerance) {
    options.budget = fit::SphereBudget::Tolerance;
    options.tolerance = *tolerance;
  } else {
    options.budget = fit::SphereBudget::PerArm;
    options.count = per_arm.value_or(10);
    if (!per_arm) said.push_back("sphere budget: 10 per arm (the paper's; none given)");
  }
  if ((options.budget != fit::SphereBudget::Tolerance && options.count < 1) ||
      (options.budget == fit::SphereBudget::Tolerance && !(options.tolerance > 0)))
    throw Error(ErrorKind::Usage, "fit", "sphere budget", "must be positive");
  if (config) options.link_spheres = config->fit.link_spheres;
  options.seed = cmd.seed.value_or(config ? static_cast<uint64_t>(config->fit.seed) : 1);
  options.threads = workerCount(cmd.threads);
  options.mirror = cmd.mirror || (config && config->fit.mirror);
  return options;
}

// Before any fitting, what would leave part of a fitted link uncovered without a word: an
// element of its body that did not load (a missing or broken mesh file, a primitive of bad
// size, a NaN or inf origin, an element urdfdom dropped), and a link the user named
// (--links, fit.links, body_links) that has no geometry. --allow-missing-meshes turns the
// broken elements into warnings (Baxter's visual torso).
void requireFittableGeometry(const FitCommandOptions& cmd, const robot::RobotModel& model,
                             const std::optional<robot::RobotConfig>& config, const fit::RobotFitOptions& options,
                             std::vector<std::string>& warnings) {
  std::vector<std::string> bodies;
  auto addBody = [&](const std::string& link) {
    const std::string body = model.movingAncestor(link).first;
    if (std::find(bodies.begin(), bodies.end(), body) == bodies.end()) bodies.push_back(body);
  };
  for (const auto& arm : options.arms)
    for (const auto& link : arm.links) addBody(link);
  for (const auto& link : options.body_links) addBody(link);
  for (const auto& body : bodies)
    for (const auto& name : model.rigidBodyLinks(body))
      for (const auto& element : model.link(name).geometry(options.geometry).elements) {
        if (element.error.empty()) continue;
        const bool mesh = element.shape == robot::GeometryElement::Shape::Mesh && element.uri.size() > 0;
        if (cmd.allow_missing_meshes)
          warnings.push_back(element.error + " (LINK FITTED WITHOUT IT: --allow-missing-meshes)");
        else
          throw Error(mesh ? ErrorKind::Mesh : ErrorKind::Geometry,
                      element.error + " (--allow-missing-meshes fits the link without it)");
      }

  std::vector<std::pair<std::string, std::string>> named;  // link, where it was named
  for (const auto& link : cmd.links) named.emplace_back(link, "--links");
  if (config) {
    for (const auto& link : config->fit.links) named.emplace_back(link, config->file.string() + " fit.links");
    for (const auto& link : config->body_links) named.emplace_back(link, config->file.string() + " body_links");
  }
  for (const auto& [link, where] : named) {
    const std::string body = model.movingAncestor(link).first;
    if (!model.rigidBodyMesh(body, options.geometry).empty()) continue;
    bool failed_to_load = false;  // already a warning above
    for (const auto& name : model.rigidBodyLinks(body))
      for (const auto& element : model.link(name).geometry(options.geometry).elements)
        failed_to_load = failed_to_load || !element.error.empty();
    if (!failed_to_load)
      throw Error(ErrorKind::Geometry, model.urdfPath().string(), "link '" + link + "'",
                  std::string("has no ") + robot::geometryKindName(options.geometry) + " geometry to fit (named in " +
                      where + ")");
  }
}

// What later commands need to find this robot again from the spheres.yaml alone.
fit::RobotRecord robotRecord(const FitCommandOptions& cmd, const std::optional<robot::RobotConfig>& config,
                             const std::vector<robot::ArmSpec>& arms, const fit::RobotFitOptions& options) {
  fit::RobotRecord record;
  record.urdf = pathRecordedIn(cmd.urdf, cmd.out);
  record.urdf_sha256 = sha256HexOfFile(cmd.urdf);
  if (config) {
    record.config = pathRecordedIn(cmd.config, cmd.out);
    record.config_sha256 = sha256HexOfFile(cmd.config);
  }
  record.geometry = robot::geometryKindName(options.geometry);
  for (const auto& [package, dir] : parsePackageDirs(cmd.package_dirs))
    record.package_dirs.emplace_back(package, pathRecordedIn(dir, cmd.out));
  for (const auto& arm : arms) record.arms.push_back({arm.name, arm.base, arm.tip, arm.tool});
  record.body_links = options.body_links;
  return record;
}

void runFit(const FitCommandOptions& cmd) {
  std::optional<robot::RobotConfig> config;
  if (!cmd.config.empty()) config = robot::loadRobotConfig(cmd.config);
  robot::LoadOptions load;
  load.package_dirs = parsePackageDirs(cmd.package_dirs);
  const robot::RobotModel model = robot::RobotModel::load(cmd.urdf, load);
  if (config) robot::checkRobotConfigAgainst(*config, model);

  std::vector<std::string> said;
  std::vector<robot::ArmSpec> arms;
  const fit::RobotFitOptions options = robotFitOptions(cmd, model, config, said, arms);
  std::vector<std::string> warnings;
  requireFittableGeometry(cmd, model, config, options, warnings);
  printWarnings(warnings);
  for (const auto& line : said) std::cout << line << "\n";
  std::cout << "fitting " << robot::geometryKindName(options.geometry) << " geometry, method "
            << fit::fitMethodName(options.method) << ", seed " << options.seed << ", " << options.threads
            << " thread(s)\n";
  fit::SphereSet set = fit::fitRobot(model, options, [](const fit::LinkSpheres& link) {
    std::cout << "  " << padded(link.link, 28) << " n=" << rightAligned(std::to_string(link.metrics.n), 2)
              << "  excess " << fixed(link.metrics.excess_ratio, 3) << "  coverage "
              << fixed(100 * link.metrics.surface_coverage, 2) << "%  " << fixed(link.metrics.fit_seconds, 2) << " s"
              << (link.note.empty() ? "" : "  (" + link.note + ")") << "\n"
              << std::flush;
  });
  set.robot = robotRecord(cmd, config, arms, options);
  std::cout << "\n" << metricsTable(set);
  if (!set.note.empty()) std::cout << "note: " << set.note << "\n";
  writeFitOutputs(cmd.out, set);
  std::cout << "wrote " << (std::filesystem::path(cmd.out) / "spheres.yaml").string() << " and "
            << (std::filesystem::path(cmd.out) / "metrics.json").string() << "\n";
  if (cmd.no_report) return;
  FitReportRequest request;
  request.model = &model;
  request.config = config ? &*config : nullptr;
  request.geometry = options.geometry;
  request.ours = set;
  request.seed = options.seed;
  request.threads = options.threads;
  request.out = cmd.out;
  request.warnings = warnings;
  writeFitReportFor(request);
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
  cmd->add_option("--method", options->method, "optimized (default) or cylinder (the paper's model)")
      ->check(CLI::IsMember({"optimized", "cylinder"}));
  cmd->add_option("--spheres-per-arm", options->spheres_per_arm, "Spheres per arm, spread over its links by need (default 10); the body links share as many");
  cmd->add_option("--spheres-per-link", options->spheres_per_link, "The same number of spheres on every link");
  cmd->add_option("--spheres-total", options->spheres_total, "Spheres for the whole robot, spread by need");
  cmd->add_option("--tolerance", options->tolerance, "Per link the fewest spheres whose excess ratio is at most this");
  cmd->add_option("--geometry", options->geometry, "collision (default) or visual")
      ->check(CLI::IsMember({"collision", "visual"}));
  cmd->add_option("--seed", options->seed, "Seed of every sample set (same seed → same spheres.yaml)");
  cmd->add_option("--threads", options->threads, "Worker threads (default: all cores); the result does not depend on it");
  cmd->add_flag("--mirror", options->mirror, "Fit one arm and mirror it onto the other when they are mirror images");
  cmd->add_flag("--allow-missing-meshes", options->allow_missing_meshes,
                "Fit a link whose mesh is missing or unreadable, or whose element is malformed, without it (warns); by default that fails, exit 4 or 5");
  cmd->add_option("--package-dir", options->package_dirs, "Where a ROS package lives: PKG=DIR (repeatable)");
  cmd->add_option("--links", options->links, "Fit only these links (comma-separated)")->delimiter(',');
  cmd->add_flag("--no-report", options->no_report, "Do not draw the report (DIR/report/index.html)");
  cmd->callback([options] { runFit(*options); });
}

}  // namespace sg::cli

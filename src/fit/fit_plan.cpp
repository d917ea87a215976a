#include "sphereguard/fit/fit_plan.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "sphereguard/common/error.h"
#include "sphereguard/robot/arm_naming.h"

namespace sg::fit {
namespace {

// The arms, body links, budget and settings of the fit; `arms_used` gets the arms as the
// config gives them or as they were proposed (for the record).
RobotFitOptions fitOptions(const FitRequest& cmd, const robot::RobotModel& model,
                           const std::optional<robot::RobotConfig>& config, std::vector<std::string>& said,
                           std::vector<robot::ArmSpec>& arms_used) {
  RobotFitOptions options;
  options.geometry = config ? config->geometry : robot::GeometryKind::Collision;
  if (!cmd.geometry.empty()) options.geometry = robot::parseGeometryKind(cmd.geometry);

  std::set<std::string> in_arms;
  if (config) {
    arms_used = config->arms;
    for (const auto& arm : config->arms) {
      options.arms.push_back({arm.name, armBodies(model, arm.base, arm.tip)});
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
      throw Error(ErrorKind::Arm, model.urdfPath().string(), "arms", "no chain of >= 6 movable joints found: give --config naming the arms");
    for (const auto& arm : arms) {
      arms_used.push_back(arm.spec);
      options.arms.push_back({arm.spec.name, armBodies(model, arm.spec.base, arm.spec.tip)});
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
    for (const auto& body : bodiesOutsideArms(model, in_arms, options.geometry)) {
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
  options.link.objective = !cmd.objective.empty() ? robot::parseFitObjective(cmd.objective)
                           : config                   ? config->fit.objective
                                                      : robot::FitObjective::Balanced;
  const std::optional<double> cap = cmd.max_protrusion ? cmd.max_protrusion : config ? config->fit.max_protrusion : std::nullopt;
  if (cap && !(*cap > 0)) throw Error(ErrorKind::Usage, "fit", "--max-protrusion", "must be positive (metres)");
  options.link.max_protrusion = cap.value_or(0.0);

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
    options.budget = SphereBudget::PerLink;
    options.count = *per_link;
  } else if (total) {
    options.budget = SphereBudget::Total;
    options.count = *total;
  } else if (tolerance) {
    options.budget = SphereBudget::Tolerance;
    options.tolerance = *tolerance;
  } else {
    options.budget = SphereBudget::PerArm;
    options.count = per_arm.value_or(10);
    if (!per_arm) said.push_back("sphere budget: 10 per arm (the paper's; none given)");
  }
  if ((options.budget != SphereBudget::Tolerance && options.count < 1) ||
      (options.budget == SphereBudget::Tolerance && !(options.tolerance > 0)))
    throw Error(ErrorKind::Usage, "fit", "sphere budget", "must be positive");
  if (config) options.link_spheres = config->fit.link_spheres;
  options.seed = cmd.seed.value_or(config ? static_cast<uint64_t>(config->fit.seed) : 1);
  options.threads = cmd.threads;
  options.mirror = cmd.mirror || (config && config->fit.mirror);
  return options;
}

// Before any fitting, what would leave part of a fitted link uncovered without a word: an
// element of its body that did not load (a missing or broken mesh file, a primitive of bad
// size, a NaN or inf origin, an element urdfdom dropped), and a link the user named
// (--links, fit.links, body_links) that has no geometry. --allow-missing-meshes turns the
// broken elements into warnings (Baxter's visual torso).
void requireFittableGeometry(const FitRequest& cmd, const robot::RobotModel& model,
                             const std::optional<robot::RobotConfig>& config, const RobotFitOptions& options,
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

}  // namespace

FitPlan planRobotFit(const FitRequest& request, const robot::RobotModel& model,
                     const std::optional<robot::RobotConfig>& config) {
  FitPlan plan;
  plan.options = fitOptions(request, model, config, plan.said, plan.arms);
  requireFittableGeometry(request, model, config, plan.options, plan.warnings);
  return plan;
}

std::string describeObjective(const RobotFitOptions& options) {
  if (options.method != FitMethod::Optimized) return "";
  const LinkFitOptions& link = options.link;
  std::string out = std::string(", objective ") + fitObjectiveName(link.objective);
  char cap[96] = "";
  if (link.objective == FitObjective::Volume) return out;
  if (link.max_protrusion > 0)
    std::snprintf(cap, sizeof cap, ", protrusion cap %.1f mm", 1e3 * link.max_protrusion);
  else if (link.objective == FitObjective::Protrusion)
    std::snprintf(cap, sizeof cap, ", protrusion cap %.2g x each link's cylinder radius", link.protrusion_share);
  return out + cap;
}

}  // namespace sg::fit

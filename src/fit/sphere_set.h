#pragma once
// A robot's spheres, per link, in each link's own frame — what fitting produces, what the
// importers of other tools' sets produce, and what the metrics and the exporters consume.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sphereguard/config/sphere.h"
#include "sphereguard/config/sphere_metrics.h"

namespace sg::fit {

using Sphere = config::Sphere;  // centers in the link's frame

using Metrics = config::SphereMetrics;  // DESIGN.md §2.2

struct LinkSpheres {
  std::string link;                // the moving link whose frame the centers are in
  std::vector<Sphere> spheres;
  Metrics metrics;                 // filled by fitting or by evaluation
  std::string method;              // "optimized (NLopt ...)", "cylinder", "imported curobo", ...
  std::string solid = "closed";    // what the inside tests used: "closed", "holes filled", "convex hull"
  bool geometryClosed() const { return solid != "convex hull"; }
  int swept_copies = 1;            // > 1: the fitted spheres copied along a prismatic joint's travel (joint_sweep.h)
  std::string note;                // anything unusual: hull used, mirrored from another link, ...
};

// What a fit was run on, recorded in its spheres.yaml so that every later command needs
// only --spheres (flags still override). Paths are as written in the file: relative to the
// spheres file's folder (absolute when it is on another root).
struct RecordedArm {
  std::string name, base, tip, tool;  // tool "" = the tip
};

struct RobotRecord {
  std::string urdf;
  std::string urdf_sha256;    // of the URDF text at fit time ("" = not recorded)
  std::string config;         // the robot config fit was given ("" = none: arms proposed)
  std::string config_sha256;
  std::string geometry = "collision";
  std::vector<std::pair<std::string, std::string>> package_dirs;  // --package-dir PKG → DIR
  std::vector<RecordedArm> arms;                                  // as fit named them
  std::vector<std::string> body_links;                            // fitted links in no arm
};

struct SphereSet {
  std::string source;              // "sphereguard fit", "curobo: FILE", ...
  std::optional<RobotRecord> robot;  // set by fit (and read back from its spheres.yaml)
  std::vector<LinkSpheres> links;
  Metrics total;                   // volume-weighted over links (ratios from summed volumes)
  std::string note;                // robot-level remarks (mirror plane and residual, defaults chosen)
  const LinkSpheres* find(const std::string& link) const {
    for (const auto& l : links)
      if (l.link == link) return &l;
    return nullptr;
  }
};

}  // namespace sg::fit

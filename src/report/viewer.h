#pragma once
// The report's 3D viewer, REPORT_DIR/viewer.html: one page that opens from file:// with no
// network and no server. three.js (Debian's libjs-three) and the page's own script are
// inlined, with the data:
//   - the sphere model: each rigid body's mesh (decimated for display) at the report's
//     configuration, and each sphere set (ours, the cylinder model, a compared set) with
//     every sphere's protrusion and each link's worst uncovered point;
//   - the simulation: each run replayed tick by tick (subsampled), both arms' spheres, the
//     link meshes posed, the closest pair joined.
// As index.html is stitched from section fragments, the fit and simulation reports each
// write their part as REPORT_DIR/viewer.fit.json / viewer.sim.json and rebuild the page from
// whichever exist.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/report/link_findings.h"
#include "sphereguard/report/robot_scene.h"
#include "sphereguard/sim/trace.h"

namespace sg::report {

// Display budgets: triangles per rigid body, frames per replayed run.
inline constexpr size_t kViewerTrianglesPerBody = 2500;
inline constexpr size_t kViewerFramesPerRun = 150;

struct ViewerSphereSet {
  std::string name;                                // "sphereguard (optimized)", "cylinder model", ...
  const fit::SphereSet* spheres = nullptr;
  std::map<std::string, LinkFindings> findings;    // per link (missing: no marks)
};

// The sphere model's data (JSON) for the viewer.
std::string viewerFitData(const RobotBodies& bodies, const std::map<std::string, Eigen::Isometry3d>& poses,
                          const std::vector<ViewerSphereSet>& sets, const std::string& title,
                          const std::string& configuration_label);

// The simulation's data (JSON): every trace replayed; meshes when `bodies` is given.
std::string viewerSimData(const config::ControlModel& model, const RobotBodies* bodies,
                          const std::vector<sim::Trace>& traces);

// Where three.js is read from: $SPHEREGUARD_THREE_JS_DIR, else Debian's libjs-three folder.
std::filesystem::path threeJsDirectory();

// Why the viewer cannot be written here ("" when it can): three.js missing.
std::string viewerUnavailableReason();

// Rebuilds REPORT_DIR/viewer.html from the data fragments present. Returns its path, or an
// empty path (and removes a stale page) when three.js is missing or no fragment exists.
std::filesystem::path writeViewer(const std::filesystem::path& report_dir, const std::string& title);

}  // namespace sg::report

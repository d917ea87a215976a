#include "sphereguard/report/viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/report/arm_spheres.h"
#include "sphereguard/report/display_mesh.h"
#include "sphereguard/report/sim_figures.h"
#include "sphereguard/report/html.h"
#include "sphereguard/report/style.h"
#include "sphereguard/sim/metrics.h"

namespace sg::report {

// The page's script (src/report/viewer.js), compiled in by CMake (viewer_script.cpp).
extern const char* const kViewerScript;

namespace {

// JSON text, written by hand: the meshes and replays are long arrays of numbers, kept short
// by a fixed resolution (0.01 mm for positions) instead of 17 significant digits.
std::string number(double value, int decimals) {
  if (!std::isfinite(value)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text = buffer;
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

constexpr int kPositionDecimals = 5;  // metres → 0.01 mm

std::string position(const Eigen::Vector3d& p) {
  return number(p.x(), kPositionDecimals) + "," + number(p.y(), kPositionDecimals) + "," +
         number(p.z(), kPositionDecimals);
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '<': out += "\\u003c"; break;  // never "</script>" inside the inlined data
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string hexColor(Color c) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
  return buffer;
}

// Position and quaternion (x, y, z, qx, qy, qz, qw).
std::string pose7(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return position(pose.translation()) + "," + number(q.x(), 6) + "," + number(q.y(), 6) + "," + number(q.z(), 6) + "," +
         number(q.w(), 6);
}

std::string meshJson(const robot::Mesh& full) {
  const robot::Mesh mesh = decimateForDisplay(full, kViewerTrianglesPerBody);
  std::string v, f;
  for (const auto& p : mesh.vertices) v += (v.empty() ? "" : ",") + position(p);
  for (const auto& t : mesh.triangles)
    f += (f.empty() ? "" : ",") + std::to_string(t[0]) + "," + std::to_string(t[1]) + "," + std::to_string(t[2]);
  return "\"v\":[" + v + "],\"f\":[" + f + "]";
}

std::string bodiesJson(const RobotBodies& bodies, const std::map<std::string, Eigen::Isometry3d>* poses) {
  std::string out = "[";
  int index = 0;
  for (const auto& body : bodies.bodies()) {
    if (index > 0) out += ",\n";
    out += "{\"link\":" + quoted(body.link) + ",\"color\":" + quoted(hexColor(style::sphereColor(index))) + ",";
    if (poses != nullptr) {
      const auto it = poses->find(body.link);
      out += "\"pose\":[" + pose7(it == poses->end() ? Eigen::Isometry3d::Identity() : it->second) + "],";
    }
    out += meshJson(body.mesh) + "}";
    ++index;
  }
  return out + "]";
}

std::string fileText(const std::filesystem::path& path) {
  return std::filesystem::exists(path) ? readFile(path) : std::string();
}

}  // namespace

std::string viewerFitData(const RobotBodies& bodies, const std::map<std::string, Eigen::Isometry3d>& poses,
                          const std::vector<ViewerSphereSet>& sets, const std::string& title,
                          const std::string& configuration_label) {
  std::string out = "{\"title\":" + quoted(title) + ",\"configuration\":" + quoted(configuration_label) +
                    ",\n\"bodies\":" + bodiesJson(bodies, &poses) + ",\n\"sets\":[";
  const Color set_colors[] = {style::kOurs, style::kCylinder, style::kOther};
  for (size_t s = 0; s < sets.size(); ++s) {
    const ViewerSphereSet& set = sets[s];
    if (s > 0) out += ",\n";
    out += "{\"name\":" + quoted(set.name) + ",\"color\":" + quoted(hexColor(set_colors[std::min<size_t>(s, 2)])) +
           ",\"links\":{";
    bool first_link = true;
    for (const auto& link : set.spheres->links) {
      if (link.spheres.empty()) continue;
      const auto found = set.findings.find(link.link);
      const LinkFindings* findings = found == set.findings.end() ? nullptr : &found->second;
      out += std::string(first_link ? "" : ",\n") + quoted(link.link) + ":{\"s\":[";
      first_link = false;
      for (size_t i = 0; i < link.spheres.size(); ++i) {
        const double protrusion =
            findings != nullptr && i < findings->sphere_protrusion.size() ? findings->sphere_protrusion[i] : std::nan("");
        out += std::string(i > 0 ? "," : "") + "[" + position(link.spheres[i].center) + "," +
               number(link.spheres[i].radius, kPositionDecimals) + "," + number(protrusion, kPositionDecimals) + "]";
      }
      out += "]";
      if (findings != nullptr && findings->uncovered())
        out += ",\"gap\":[" + position(findings->worst_gap_point) + "," + number(findings->worst_gap, kPositionDecimals) + "]";
      if (findings != nullptr && findings->most_protruding >= 0 &&
          findings->protrusion > LinkFindings::kCoverageTolerance)
        out += ",\"protrusion\":[" + position(findings->protrusion_point) + "," + position(findings->protrusion_foot) +
               "," + number(findings->protrusion, kPositionDecimals) + "]";
      if (link.metrics.n > 0)
        out += ",\"metrics\":{\"coverage\":" + number(link.metrics.surface_coverage, 6) +
               ",\"excess\":" + number(link.metrics.excess_ratio, 4) +
               ",\"protrusion_max\":" + number(link.metrics.protrusion_max, kPositionDecimals) +
               ",\"gap_max\":" + number(link.metrics.gap_max, kPositionDecimals) + "}";
      out += "}";
    }
    out += "}}";
  }
  return out + "]}";
}

std::string viewerSimData(const config::ControlModel& model, const RobotBodies* bodies,
                          const std::vector<sim::Trace>& traces) {
  const auto ignored = ignoredLinkPairs(model);
  std::string out = "{\"robot\":" + quoted(model.robot_name) + ",\n\"bodies\":" +
                    (bodies != nullptr ? bodiesJson(*bodies, nullptr) : std::string("[]")) + ",\n\"body_spheres\":[";
  for (size_t i = 0; i < model.body.size(); ++i)
    out += std::string(i > 0 ? "," : "") + "[" + position(model.body[i].center) + "," +
           number(model.body[i].radius, kPositionDecimals) + "]";
  out += "],\n\"runs\":[";
  const Color arm_colors[] = {style::kLeftArm, style::kRightArm};
  bool first_run = true;
  for (const auto& trace : traces) {
    if (trace.samples.empty() || model.arms.size() < 2) continue;
    const sim::RunMetrics metrics = sim::computeMetrics(trace);
    out += std::string(first_run ? "" : ",\n") + "{\"scenario\":" + quoted(trace.scenario) +
           ",\"controller\":" + quoted(trace.controller) + ",\"result\":" +
           quoted(metrics.collision_ticks > 0 ? "collision" : metrics.success ? "reached" : "not reached") +
           ",\"arms\":[";
    first_run = false;
    for (int arm = 0; arm < 2; ++arm) {
      const ArmSpheres at_zero = placeSpheres(model.arms[arm], Eigen::VectorXd());
      std::string radii;
      for (double r : at_zero.radii) radii += (radii.empty() ? "" : ",") + number(r, kPositionDecimals);
      out += std::string(arm > 0 ? "," : "") + "{\"name\":" + quoted(trace.arm_names[arm]) + ",\"color\":" +
             quoted(hexColor(arm_colors[arm])) + ",\"radii\":[" + radii + "],\"target\":[" +
             position(trace.targets[arm]) + "]}";
    }
    out += "],\"frames\":[";
    // Evenly spaced ticks, always including the last and the closest approach.
    const size_t n = trace.samples.size();
    std::vector<size_t> ticks;
    const size_t step = std::max<size_t>(1, (n + kViewerFramesPerRun - 1) / kViewerFramesPerRun);
    for (size_t k = 0; k < n; k += step) ticks.push_back(k);
    if (ticks.back() != n - 1) ticks.push_back(n - 1);
    const int closest = closestApproachTick(trace);
    if (closest >= 0) ticks.push_back(static_cast<size_t>(closest));
    std::sort(ticks.begin(), ticks.end());
    ticks.erase(std::unique(ticks.begin(), ticks.end()), ticks.end());
    for (size_t k = 0; k < ticks.size(); ++k) {
      const sim::TraceSample& sample = trace.samples[ticks[k]];
      const ArmSpheres first = placeSpheres(model.arms[0], sample.q[0]);
      const ArmSpheres second = placeSpheres(model.arms[1], sample.q[1]);
      const SpherePair pair = closestSpherePair(first, second, ignored);
      std::string centers[2];
      for (const auto& c : first.centers) centers[0] += (centers[0].empty() ? "" : ",") + position(c);
      for (const auto& c : second.centers) centers[1] += (centers[1].empty() ? "" : ",") + position(c);
      out += std::string(k > 0 ? ",\n" : "") + "{\"t\":" + number(sample.t, 3) + ",\"c\":[[" + centers[0] + "],[" +
             centers[1] + "]],\"pair\":[" + std::to_string(pair.a) + "," + std::to_string(pair.b) +
             "],\"beta\":" + number(pair.beta, 3) + ",\"gap\":" + number(sample.sphere_gap, kPositionDecimals) +
             ",\"distance\":" + number(sample.true_distance, kPositionDecimals) +
             ",\"status\":" + quoted(sample.final_state ? "end" : runtime::statusName(sample.status)) +
             ",\"closest\":" + (static_cast<int>(ticks[k]) == closest ? "true" : "false");
      if (bodies != nullptr) {
        const auto poses = linkPoses(bodies->robot(), armJointValues(model, sample.q));
        std::string flat;
        for (const auto& body : bodies->bodies()) {
          const auto it = poses.find(body.link);
          flat += (flat.empty() ? "" : ",") + pose7(it == poses.end() ? Eigen::Isometry3d::Identity() : it->second);
        }
        out += ",\"poses\":[" + flat + "]";
      }
      out += "}";
    }
    out += "]}";
  }
  return out + "]}";
}

std::filesystem::path threeJsDirectory() {
  if (const char* dir = std::getenv("SPHEREGUARD_THREE_JS_DIR"); dir != nullptr && *dir != '\0') return dir;
  return "/usr/share/javascript/three";
}

namespace {
std::filesystem::path threeJsFile() { return threeJsDirectory() / "three.min.js"; }
std::filesystem::path orbitControlsFile() { return threeJsDirectory() / "examples/js/controls/OrbitControls.js"; }
}  // namespace

std::string viewerUnavailableReason() {
  for (const auto& file : {threeJsFile(), orbitControlsFile()})
    if (!std::filesystem::exists(file))
      return "three.js not found (" + file.string() + "; Debian: apt-get install libjs-three, or set SPHEREGUARD_THREE_JS_DIR)";
  return "";
}

std::filesystem::path writeViewer(const std::filesystem::path& report_dir, const std::string& title) {
  const std::filesystem::path page_path = report_dir / kViewerFile;
  const std::string fit = fileText(report_dir / kViewerFitData);
  const std::string sim = fileText(report_dir / kViewerSimData);
  if (!viewerUnavailableReason().empty() || (fit.empty() && sim.empty())) {
    std::error_code ignored;
    std::filesystem::remove(page_path, ignored);
    return {};
  }
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                     htmlEscape(title) + " · 3D viewer</title>\n</head>\n<body>\n";
  // three.js first (it defines the global THREE), then its orbit controls, the data, the app.
  page += "<script>\n" + readFile(threeJsFile()) + "\n</script>\n";
  page += "<script>\n" + readFile(orbitControlsFile()) + "\n</script>\n";
  page += "<script>\nconst SG_TITLE = " + quoted(title) + ";\nconst SG_FIT = " + (fit.empty() ? "null" : fit) +
          ";\nconst SG_SIM = " + (sim.empty() ? "null" : sim) + ";\n</script>\n";
  page += "<script>\n" + std::string(kViewerScript) + "\n</script>\n</body>\n</html>\n";
  writeFileAtomically(page_path, page);
  return page_path;
}

}  // namespace sg::report

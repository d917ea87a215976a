#include "sphereguard/robot/demo_robot.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <tuple>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"

namespace sg::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSegmentsAround = 32;      // polygon sides of every solid of revolution
constexpr int kBallSteps = 16;           // profile steps over the half circle of a ball
constexpr double kMaxProfileStep = 0.012;  // m: keeps triangles short along a shaft

// ---------------------------------------------------------------------------------------
// Solids of revolution. A link is the union of balls and frustums centred on one axis;
// the union of such solids is again a solid of revolution whose radius at each station s
// is the largest radius of the parts there, so one closed surface (no overlapping shells)
// describes it exactly.

struct ProfilePart {
  double from = 0, to = 0;       // domain along the axis
  double r_from = 0, r_to = 0;   // frustum radii at its ends
  bool is_ball = false;          // ball: centre (from + to) / 2, radius (to - from) / 2

  double radiusAt(double s) const {
    if (s < from || s > to) return -1;
    if (is_ball) return std::sqrt(std::max(0.0, (s - from) * (to - s)));  // exactly 0 at the poles
    return r_from + (r_to - r_from) * (s - from) / (to - from);
  }
};

using Profile = std::vector<ProfilePart>;

ProfilePart frustum(double from, double to, double r_from, double r_to) { return {from, to, r_from, r_to, false}; }
ProfilePart cylinder(double from, double to, double r) { return frustum(from, to, r, r); }
ProfilePart ball(double centre, double r) { return {centre - r, centre + r, 0, 0, true}; }

// Radius of the union at s; side < 0 takes the limit from below, side > 0 from above, so
// that a step (a flange) yields both of its radii. -1 where no part covers s.
double unionRadius(const Profile& profile, double s, int side) {
  double r = -1;
  for (const auto& p : profile) {
    if (side < 0 && !(p.from < s && s <= p.to)) continue;
    if (side > 0 && !(p.from <= s && s < p.to)) continue;
    if (side == 0 && !(p.from <= s && s <= p.to)) continue;
    r = std::max(r, p.radiusAt(s));
  }
  return r;
}

int dominantPart(const Profile& profile, double s) {
  int best = -1;
  double r = -1;
  for (int i = 0; i < static_cast<int>(profile.size()); ++i) {
    const double ri = profile[i].radiusAt(s);
    if (ri > r) r = ri, best = i;
  }
  return best;
}

// Stations (s, r) of the union's outline, from the start pole / cap centre (r = 0) to the
// end one. Balls are sampled by angle, shafts every kMaxProfileStep, and the points where
// one part takes over from another are found by bisection, so the outline has its kinks.
std::vector<Eigen::Vector2d> profileOutline(const Profile& profile, const std::string& link) {
  std::vector<double> stations;
  for (const auto& p : profile) {
    stations.push_back(p.from);
    stations.push_back(p.to);
    if (p.is_ball) {
      const double c = 0.5 * (p.from + p.to), r = 0.5 * (p.to - p.from);
      for (int k = 1; k < kBallSteps; ++k) stations.push_back(c - r * std::cos(kPi * k / kBallSteps));
    }
  }
  std::sort(stations.begin(), stations.end());
  stations.erase(std::unique(stations.begin(), stations.end(), [](double a, double b) { return b - a < 1e-9; }),
                 stations.end());
  std::vector<double> dense;
  for (size_t i = 0; i + 1 < stations.size(); ++i) {
    const double a = stations[i], b = stations[i + 1];
    const int steps = static_cast<int>(std::ceil((b - a) / kMaxProfileStep - 1e-9));
    for (int k = 0; k < steps; ++k) {
      const double s0 = a + (b - a) * k / steps, s1 = a + (b - a) * (k + 1) / steps;
      dense.push_back(s0);
      const double eps = 1e-9 * (s1 - s0);
      const int left = dominantPart(profile, s0 + eps), right = dominantPart(profile, s1 - eps);
      if (left == right || left < 0 || right < 0) continue;
      double lo = s0, hi = s1;  // radiusAt(left) - radiusAt(right) changes sign in between
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (profile[left].radiusAt(mid) >= profile[right].radiusAt(mid) ? lo : hi) = mid;
      }
      const double crossing = 0.5 * (lo + hi);
      if (crossing - s0 > 1e-6 && s1 - crossing > 1e-6) dense.push_back(crossing);
    }
  }
  dense.push_back(stations.back());

  std::vector<Eigen::Vector2d> outline;
  auto add = [&](double s, double r) {
    if (r < 1e-9) r = 0;
    if (!outline.empty() && std::abs(outline.back().x() - s) < 1e-12 && std::abs(outline.back().y() - r) < 1e-12) return;
    outline.emplace_back(s, r);
  };
  for (double s : dense) {
    add(s, unionRadius(profile, s, -1));
    add(s, unionRadius(profile, s, +1));
  }
  if (outline.front().y() != 0 || outline.back().y() != 0)
    throw Error(ErrorKind::Internal, "demo robot", link, "profile does not close at its ends");
  for (size_t i = 1; i + 1 < outline.size(); ++i)
    if (outline[i].y() <= 0) throw Error(ErrorKind::Internal, "demo robot", link, "profile has a gap");
  return outline;
}

// Closed surface of revolution about local z of an outline that runs from r = 0 to r = 0.
Mesh revolve(const std::vector<Eigen::Vector2d>& outline) {
  Mesh mesh;
  const int first = 0, last = static_cast<int>(outline.size()) - 1;
  mesh.vertices.emplace_back(0, 0, outline[first].x());
  std::vector<int> ring_start;
  for (int i = first + 1; i < last; ++i) {
    ring_start.push_back(static_cast<int>(mesh.vertices.size()));
    for (int j = 0; j < kSegmentsAround; ++j) {
      const double a = 2 * kPi * j / kSegmentsAround;
      mesh.vertices.emplace_back(outline[i].y() * std::cos(a), outline[i].y() * std::sin(a), outline[i].x());
    }
  }
  const int end_pole = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, outline[last].x());
  auto at = [&](size_t ring, int j) { return ring_start[ring] + (j % kSegmentsAround); };
  for (int j = 0; j < kSegmentsAround; ++j) mesh.triangles.emplace_back(0, at(0, j + 1), at(0, j));
  for (size_t ring = 0; ring + 1 < ring_start.size(); ++ring)
    for (int j = 0; j < kSegmentsAround; ++j) {
      mesh.triangles.emplace_back(at(ring, j), at(ring, j + 1), at(ring + 1, j + 1));
      mesh.triangles.emplace_back(at(ring, j), at(ring + 1, j + 1), at(ring + 1, j));
    }
  const size_t top = ring_start.size() - 1;
  for (int j = 0; j < kSegmentsAround; ++j) mesh.triangles.emplace_back(end_pole, at(top, j), at(top, j + 1));
  return mesh;
}

// Volume of the smooth union, by Simpson's rule between the parts' ends (the integrand is
// smooth there except at take-over points, where the fine step keeps the error tiny).
double profileVolume(const Profile& profile) {
  std::vector<double> breaks;
  for (const auto& p : profile) breaks.push_back(p.from), breaks.push_back(p.to);
  std::sort(breaks.begin(), breaks.end());
  double volume = 0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    if (b - a < 1e-12) continue;
    const int n = 2000;  // even
    const double h = (b - a) / n;
    auto area = [&](double s) {
      const double r = std::max(0.0, unionRadius(profile, s, 0));
      return kPi * r * r;
    };
    double sum = area(a + 1e-12 * h) + area(b - 1e-12 * h);
    for (int k = 1; k < n; ++k) sum += area(a + k * h) * (k % 2 ? 4 : 2);
    volume += sum * h / 3;
  }
  return volume;
}

// Rotation taking local z (the axis of revolution) onto `direction`.
Eigen::Isometry3d axisFrame(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), d = direction.normalized();
  const Eigen::Vector3d cross = z.cross(d);
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  if (cross.norm() > 1e-12)
    frame.linear() = Eigen::AngleAxisd(std::atan2(cross.norm(), z.dot(d)), cross.normalized()).toRotationMatrix();
  else if (d.z() < 0)
    frame.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return frame;
}

Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& transform) {
  Mesh out;
  out.append(mesh, transform);
  return out;
}

// ---------------------------------------------------------------------------------------
// Rounded box (the torso): the Minkowski sum of a box and a ball. A lattice on the outer
// cube's faces is mapped onto it point by point (nearest point of the inner box plus the
// radius along the offset), which is one-to-one, so the lattice's closed topology carries
// over. Lattice lines in the rounded bands are spaced by equal angles (h + r tan a).

std::vector<double> roundedBoxStations(double inner_half, double radius, double flat_step, int arc_steps) {
  std::vector<double> positive;
  const int flat = std::max(1, static_cast<int>(std::ceil(inner_half / flat_step)));
  for (int k = 0; k <= flat; ++k) positive.push_back(inner_half * k / flat);
  for (int k = 1; k <= arc_steps; ++k) positive.push_back(inner_half + radius * std::tan(0.25 * kPi * k / arc_steps));
  std::vector<double> all;
  for (size_t k = positive.size(); k-- > 1;) all.push_back(-positive[k]);
  all.insert(all.end(), positive.begin(), positive.end());
  return all;
}

Mesh roundedBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_size, double radius) {
  const Eigen::Vector3d inner = half_size - Eigen::Vector3d::Constant(radius);
  std::array<std::vector<double>, 3> t;
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) {
    t[a] = roundedBoxStations(inner[a], radius, 0.04, 4);
    n[a] = static_cast<int>(t[a].size()) - 1;
  }
  Mesh mesh;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](std::array<int, 3> ijk) {
    auto [it, inserted] = index.emplace(ijk, static_cast<int>(mesh.vertices.size()));
    if (inserted) {
      const Eigen::Vector3d p(t[0][ijk[0]], t[1][ijk[1]], t[2][ijk[2]]);
      const Eigen::Vector3d nearest = p.cwiseMax(-inner).cwiseMin(inner);
      mesh.vertices.push_back(centre + nearest + radius * (p - nearest).normalized());
    }
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // (u, v, axis) is right-handed
    for (int side : {0, 1}) {
      for (int i = 0; i < n[u]; ++i)
        for (int j = 0; j < n[v]; ++j) {
          auto at = [&](int di, int dj) {
            std::array<int, 3> ijk{};
            ijk[axis] = side ? n[axis] : 0;
            ijk[u] = i + di;
            ijk[v] = j + dj;
            return vertex(ijk);
          };
          const int a = at(0, 0), b = at(1, 0), c = at(1, 1), d = at(0, 1);
          if (side) {
            mesh.triangles.emplace_back(a, b, c);
            mesh.triangles.emplace_back(a, c, d);
          } else {
            mesh.triangles.emplace_back(a, c, b);
            mesh.triangles.emplace_back(a, d, c);
          }
        }
    }
  }
  return mesh;
}

double roundedBoxVolume(const Eigen::Vector3d& half_size, double radius) {
  const Eigen::Vector3d e = 2 * (half_size - Eigen::Vector3d::Constant(radius));  // inner edge lengths
  return e.prod() + 2 * radius * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x()) +
         kPi * radius * radius * e.sum() + 4.0 / 3.0 * kPi * radius * radius * radius;
}

// ---------------------------------------------------------------------------------------
// Gripper: one closed prism, the U-shaped outline of palm and two fingers (in the plane of
// the approach direction -z and the finger direction y) extruded across x.

struct GripperDesign {
  double palm_length = 0.05, palm_half_width = 0.05, finger_length = 0.06, finger_width = 0.016, half_thickness = 0.025;
  double tipDistance() const { return palm_length + finger_length; }
};

Mesh gripperMesh(const GripperDesign& g) {
  const double p = g.palm_length, f = g.palm_length + g.finger_length, w = g.palm_half_width, t = g.finger_width;
  // Outline (approach depth a, lateral b), counter-clockwise in the (a, b) plane.
  const std::array<Eigen::Vector2d, 8> outline{{{0, -w}, {f, -w}, {f, -w + t}, {p, -w + t},
                                               {p, w - t}, {f, w - t}, {f, w}, {0, w}}};
  Mesh mesh;
  for (double x : {-g.half_thickness, g.half_thickness})
    for (const auto& q : outline) mesh.vertices.emplace_back(x, q.y(), 0.0 - q.x());  // no -0 in the file
  // Cap triangles over the outline's vertices only (no T-junctions with the side walls).
  const std::array<Eigen::Vector3i, 6> cap{{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 7}, {4, 5, 6}, {4, 6, 7}}};
  // Vertex (x, b, -a): (a, b) -> (y, z) = (b, -a) keeps orientation, so the cap at +x
  // keeps the outline's order and the cap at -x reverses it.
  for (const auto& c : cap) {
    mesh.triangles.emplace_back(c[0] + 8, c[1] + 8, c[2] + 8);
    mesh.triangles.emplace_back(c[0], c[2], c[1]);
  }
  for (int i = 0; i < 8; ++i) {
    const int j = (i + 1) % 8;
    mesh.triangles.emplace_back(i, j, j + 8);
    mesh.triangles.emplace_back(i, j + 8, i + 8);
  }
  return mesh;
}

double gripperVolume(const GripperDesign& g) {
  return (g.palm_length * 2 * g.palm_half_width + 2 * g.finger_length * g.finger_width) * 2 * g.half_thickness;
}

// Axis-aligned box [min, max], outward triangles (TorsoTwin's palm and fingers).
Mesh axisBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  Mesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(), (i & 4) ? max.z() : min.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.emplace_back(q[0], q[1], q[2]);
    mesh.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return mesh;
}

// The mesh without its triangles that lie in the plane z = level: an open bottom.
Mesh withoutFacesAt(const Mesh& mesh, double level) {
  Mesh out;
  out.vertices = mesh.vertices;
  for (const auto& t : mesh.triangles) {
    bool in_plane = true;
    for (int k = 0; k < 3; ++k) in_plane = in_plane && std::abs(mesh.vertices[t[k]].z() - level) < 1e-12;
    if (!in_plane) out.triangles.push_back(t);
  }
  return out;
}

// Mirror across the sagittal (x-z) plane; reversing each triangle keeps normals outward.
Mesh mirrored(const Mesh& mesh) {
  Mesh out = mesh;
  for (auto& v : out.vertices) v.y() = -v.y();
  for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

// Signed volume check at build time: a wrongly oriented builder is a bug, not an output.
void requireOutward(const Mesh& mesh, const std::string& link) {
  double volume = 0;
  for (const auto& t : mesh.triangles)
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6;
  if (!(volume > 0)) throw Error(ErrorKind::Internal, "demo robot", link, "mesh is not outward-oriented");
}

// ---------------------------------------------------------------------------------------
// The design.

struct ArmJoint {
  Eigen::Vector3d origin;  // in the parent link's frame (all arm frames are parallel at q = 0)
  Eigen::Vector3d axis;
  double lower, upper, velocity, effort;
};

struct ArmLink {
  Eigen::Vector3d direction;  // axis of revolution, from this link's joint towards the next
  Profile profile;
};

constexpr double kTorsoHeight = 0.55;
constexpr double kPedestalHeight = 0.80;
const Eigen::Vector3d kTorsoHalfSize(0.11, 0.13, kTorsoHeight / 2);
constexpr double kTorsoEdgeRadius = 0.04;

// Left arm; the right arm is its mirror image. Lengths: shoulder (joint 2) to elbow
// 0.30 m, elbow to wrist pitch (joint 6) 0.29 m. The limits keep every configuration
// inside them off the torso, head, pedestal and the arm itself (tests/cli checks the limit
// box's corners and random configurations against the meshes): no adduction past the
// vertical (joint 2), little swing backwards and a raise to 80 degrees at most (joint 1,
// so the hand cannot fold onto the head), the elbow bends forward only, and the upper-arm
// rotation (joint 3) turns the elbow's plane inwards only a little. The price: a hand
// reaches about 4 cm past the sagittal plane, enough for the hands to meet (and collide)
// in front, which is the conflict the controller exists for.
const std::array<ArmJoint, 7> kLeftJoints{{
    {{0, 0.15, 0.47}, {0, -1, 0}, -0.3, 1.4, 1.5, 80},  // shoulder pitch (+: arm forward)
    {{0, 0.09, 0}, {1, 0, 0}, 0.0, 1.6, 1.5, 80},       // shoulder roll (+: arm outward)
    {{0, 0, -0.07}, {0, 0, 1}, -0.3, 1.2, 1.8, 40},     // upper-arm yaw
    {{0, 0, -0.23}, {0, -1, 0}, 0.0, 2.2, 1.8, 40},     // elbow (+: forearm forward)
    {{0, 0, -0.24}, {0, 0, 1}, -2.8, 2.8, 2.2, 15},     // wrist yaw (forearm roll)
    {{0, 0, -0.05}, {0, -1, 0}, -1.3, 1.3, 2.5, 15},    // wrist pitch
    {{0, 0, -0.06}, {0, 0, 1}, -3.0, 3.0, 2.5, 15},     // wrist roll
}};

std::array<ArmLink, 7> leftLinks() {
  const Eigen::Vector3d down(0, 0, -1), out(0, 1, 0);
  return {{
      {out, {cylinder(-0.02, 0.07, 0.055), ball(0.09, 0.065)}},               // shoulder housing
      {down, {ball(0, 0.06), cylinder(0, 0.07, 0.05)}},                       // shoulder roll
      {down, {cylinder(0, 0.23, 0.045), ball(0.23, 0.055)}},                  // upper arm, elbow housing
      {down, {ball(0, 0.05), frustum(0, 0.24, 0.045, 0.036), cylinder(0.215, 0.24, 0.04)}},  // forearm
      {down, {cylinder(0, 0.05, 0.036), ball(0.05, 0.042)}},                  // wrist pitch housing
      {down, {ball(0, 0.038), cylinder(0, 0.06, 0.033)}},                     // wrist
      {down, {cylinder(0, 0.03, 0.035), cylinder(0.03, 0.04, 0.045)}},        // tool flange
  }};
}
constexpr double kFlangeLength = 0.04;  // joint 7 to the gripper's mount face

std::string num(double value) {
  if (std::abs(value) < 1e-12) value = 0;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

struct UrdfWriter {
  std::string text;

  void link(const std::string& name, const std::string& mesh_path) {
    if (mesh_path.empty()) {  // a frame without geometry
      text += "  <link name=\"" + name + "\"/>\n";
      return;
    }
    text += "  <link name=\"" + name + "\">\n";
    for (const char* element : {"visual", "collision"}) {
      text += std::string("    <") + element + ">\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n";
      text += "      <geometry><mesh filename=\"" + mesh_path + "\"/></geometry>\n";
      text += std::string("    </") + element + ">\n";
    }
    text += "  </link>\n";
  }
  void fixedJoint(const std::string& name, const std::string& parent, const std::string& child,
                  const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy = Eigen::Vector3d::Zero()) {
    text += "  <joint name=\"" + name + "\" type=\"fixed\">\n    <parent link=\"" + parent + "\"/>\n    <child link=\"" +
            child + "\"/>\n    <origin xyz=\"" + vec(xyz) + "\" rpy=\"" + vec(rpy) + "\"/>\n  </joint>\n";
  }
  void revoluteJoint(const std::string& name, const std::string& parent, const std::string& child, const ArmJoint& j) {
    movableJoint("revolute", name, parent, child, j);
  }
  void movableJoint(const std::string& type, const std::string& name, const std::string& parent,
                    const std::string& child, const ArmJoint& j) {
    text += "  <joint name=\"" + name + "\" type=\"" + type + "\">\n    <parent link=\"" + parent +
            "\"/>\n    <child link=\"" + child + "\"/>\n    <origin xyz=\"" + vec(j.origin) +
            "\" rpy=\"0 0 0\"/>\n    <axis xyz=\"" + vec(j.axis) + "\"/>\n    <limit lower=\"" + num(j.lower) +
            "\" upper=\"" + num(j.upper) + "\" velocity=\"" + num(j.velocity) + "\" effort=\"" + num(j.effort) +
            "\"/>\n  </joint>\n";
  }
};

}  // namespace

DemoRobot buildDemoRobot(DemoVariant variant) {
  const bool twin = variant == DemoVariant::TorsoTwin;
  DemoRobot robot;
  robot.name = twin ? "sg_torso_twin" : "demo_dual_arm";
  robot.urdf_file = robot.name + ".urdf";
  auto add_mesh = [&](const std::string& link, Mesh mesh, double volume) {
    requireOutward(mesh, link);
    robot.meshes.push_back({link, "meshes/" + link + ".stl", std::move(mesh), volume});
    return robot.meshes.back().relative_path;
  };
  auto add_revolved = [&](const std::string& link, const Profile& profile, const Eigen::Vector3d& direction) {
    return add_mesh(link, transformed(revolve(profileOutline(profile, link)), axisFrame(direction)), profileVolume(profile));
  };
  // The demo says the side first (left_link3); TorsoTwin by a suffix only (link3_l).
  auto named = [twin](const std::string& side, const std::string& stem) {
    return twin ? stem + "_" + side.substr(0, 1) : side + "_" + stem;
  };

  UrdfWriter urdf;
  urdf.text = "<?xml version=\"1.0\"?>\n"
              "<!-- Generated by 'sphereguard make-demo-robot" + std::string(twin ? " --variant torso-twin" : "") +
              "'; do not edit: change src/robot/demo_robot.cpp. -->\n"
              "<robot name=\"" + robot.name + "\">\n";

  const Profile pedestal{frustum(0, 0.05, 0.26, 0.22), cylinder(0.05, kPedestalHeight - 0.04, 0.045),
                         cylinder(kPedestalHeight - 0.04, kPedestalHeight, 0.07)};
  urdf.link("base", add_revolved("base", pedestal, Eigen::Vector3d::UnitZ()));
  const Mesh torso = roundedBox({0, 0, kTorsoHeight / 2}, kTorsoHalfSize, kTorsoEdgeRadius);
  requireOutward(torso, "torso");
  const double torso_volume = roundedBoxVolume(kTorsoHalfSize, kTorsoEdgeRadius);
  if (twin) {
    // Open at the bottom, where it sits on the pedestal: the mesh is not a closed surface.
    robot.meshes.push_back({"torso", "meshes/torso.stl", withoutFacesAt(torso, 0.0), torso_volume});
    urdf.link("torso", robot.meshes.back().relative_path);
    urdf.movableJoint("revolute", "torso_yaw", "base", "torso",
                      {{0, 0, kPedestalHeight}, {0, 0, 1}, -0.6, 0.6, 1.0, 200});
  } else {
    urdf.link("torso", add_mesh("torso", torso, torso_volume));
    urdf.fixedJoint("torso_joint", "base", "torso", {0, 0, kPedestalHeight});
  }
  const Profile head{cylinder(0, 0.08, 0.045), ball(0.15, 0.085)};
  urdf.link("head", add_revolved("head", head, Eigen::Vector3d::UnitZ()));
  urdf.fixedJoint("head_joint", "torso", "head", {0, 0, kTorsoHeight});

  const auto links = leftLinks();
  const GripperDesign gripper;
  std::array<Mesh, 7> left_link_meshes;
  std::array<double, 7> link_volumes{};
  for (int k = 0; k < 7; ++k) {
    const std::string name = "left_link" + std::to_string(k + 1);
    left_link_meshes[k] = transformed(revolve(profileOutline(links[k].profile, name)), axisFrame(links[k].direction));
    link_volumes[k] = profileVolume(links[k].profile);
  }
  const Mesh left_gripper = gripperMesh(gripper);
  // TorsoTwin's gripper in three bodies: the palm, and the fingers at their closed positions
  // (the frames of all three coincide at q = 0), each opening outwards along its own y.
  const double p = gripper.palm_length, f = gripper.tipDistance(), w = gripper.palm_half_width,
               t = gripper.finger_width, h = gripper.half_thickness;
  const Mesh left_palm = axisBox({-h, -w, -p}, {h, w, 0});
  const Mesh left_finger_a = axisBox({-h, -w, -f}, {h, -w + t, -p});
  const Mesh left_finger_b = axisBox({-h, w - t, -f}, {h, w, -p});
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();

  for (const std::string side : {"left", "right"}) {
    const bool right = side == "right";
    auto sided = [&](const Mesh& mesh) { return right ? mirrored(mesh) : mesh; };
    std::string parent = "torso";
    for (int k = 0; k < 7; ++k) {
      const std::string link = named(side, "link" + std::to_string(k + 1));
      urdf.link(link, add_mesh(link, sided(left_link_meshes[k]), link_volumes[k]));
      ArmJoint joint = kLeftJoints[k];
      if (right) {
        joint.origin = mirror * joint.origin;
        joint.axis = -(mirror * joint.axis);
      }
      urdf.revoluteJoint(named(side, "joint" + std::to_string(k + 1)), parent, link, joint);
      parent = link;
    }
    const std::string gripper_link = named(side, twin ? "palm" : "gripper");
    if (twin) {
      urdf.link(gripper_link, add_mesh(gripper_link, sided(left_palm), 2 * h * 2 * w * p));
      for (const auto& [stem, mesh, outward] :
           {std::tuple{std::string("finger_a"), left_finger_a, Eigen::Vector3d(0, -1, 0)},
            std::tuple{std::string("finger_b"), left_finger_b, Eigen::Vector3d(0, 1, 0)}}) {
        const std::string finger = named(side, stem);
        urdf.link(finger, add_mesh(finger, sided(mesh), 2 * h * t * (f - p)));
        // A translation mirrors without the sign change of a rotation axis.
        urdf.movableJoint("prismatic", named(side, stem + "_joint"), gripper_link, finger,
                          {Eigen::Vector3d::Zero(), right ? Eigen::Vector3d(mirror * outward) : outward, 0.0, 0.015,
                           0.05, 20});
      }
    } else {
      urdf.link(gripper_link, add_mesh(gripper_link, sided(left_gripper), gripperVolume(gripper)));
    }
    urdf.fixedJoint(named(side, "gripper_joint"), parent, gripper_link, {0, 0, -kFlangeLength});
    // Tool frame at the finger tips, z along the approach direction.
    urdf.link(named(side, "tool"), "");
    urdf.fixedJoint(named(side, "tool_joint"), gripper_link, named(side, "tool"), {0, 0, -gripper.tipDistance()},
                    {right ? -kPi : kPi, 0, 0});
  }
  urdf.text += "</robot>\n";
  robot.urdf = std::move(urdf.text);
  return robot;
}

std::string binaryStl(const Mesh& mesh, const std::string& solid_name) {
  std::string bytes(80, ' ');
  const std::string header = "sphereguard " + solid_name;
  bytes.replace(0, std::min<size_t>(header.size(), 80), header.substr(0, 80));
  auto put_u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  auto put_float = [&](double value) {
    const float f = static_cast<float>(value);
    uint32_t bits;
    std::memcpy(&bits, &f, 4);
    put_u32(bits);
  };
  put_u32(static_cast<uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    for (const Eigen::Vector3d* v : {&normal, &a, &b, &c})
      for (int i = 0; i < 3; ++i) put_float((*v)[i]);
    bytes.push_back(0);
    bytes.push_back(0);
  }
  return bytes;
}

std::vector<std::filesystem::path> writeDemoRobot(const std::filesystem::path& out_dir, DemoVariant variant) {
  const DemoRobot robot = buildDemoRobot(variant);
  std::vector<std::filesystem::path> written;
  written.push_back(out_dir / robot.urdf_file);
  writeFileAtomically(written.back(), robot.urdf);
  for (const auto& m : robot.meshes) {
    written.push_back(out_dir / m.relative_path);
    writeFileAtomically(written.back(), binaryStl(m.mesh, robot.name + " " + m.link));
  }
  return written;
}

}  // namespace sg::robot

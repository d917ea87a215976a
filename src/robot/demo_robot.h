#pragma once
// The project's own demo robot, "demo_dual_arm": a pedestal, a torso with a head and two
// mirror-image 7-DOF arms at the shoulders, reaching into the same workspace in front of
// the torso (in the spirit of the paper's robot and Baxter, at human scale). It is generated
// by code — URDF text plus one binary STL per link — so that every committed byte can be
// reproduced by `sphereguard make-demo-robot` and checked by the tests.
//
// Frames: x forward, y to the robot's left, z up; metres and radians. At the zero pose both
// arms hang down beside the torso. The right arm is the left one mirrored across the
// torso's sagittal plane (y -> -y): its joint origins are mirrored, its joint axes are
// the mirrored axes negated (a reflection flips the sense of rotation), so the same joint
// values give mirror-image poses, and its meshes are the left meshes mirrored.
#include <filesystem>
#include <string>
#include <vector>

#include "sphereguard/robot/mesh.h"

namespace sg::robot {

struct DemoLinkMesh {
  std::string link;           // URDF link name
  std::string relative_path;  // mesh file, relative to the URDF's folder ("meshes/torso.stl")
  Mesh mesh;                  // outward-oriented, in the link frame; closed but for TorsoTwin's torso
  // Volume of the smooth solid the mesh approximates (profile of revolution, rounded box
  // or extruded outline), computed from the design, not from the triangles.
  double design_volume = 0;
};

struct DemoRobot {
  std::string name;       // "demo_dual_arm"
  std::string urdf_file;  // "demo_dual_arm.urdf"
  std::string urdf;       // the URDF text
  std::vector<DemoLinkMesh> meshes;
};

// Which robot to build. Standard is the demo. TorsoTwin is the same arms built the way other
// vendors build robots, so that the suite meets what the demo never shows it: arms on a
// revolute torso joint (torso_yaw, ±0.6 rad), names that say the side only by a suffix
// (link1_l, joint1_r, ...), a palm with two fingers on prismatic joints (finger_a_l,
// finger_b_l: 0-15 mm outwards) and a torso mesh that is open at the bottom (not closed,
// as many vendor meshes are not).
enum class DemoVariant { Standard, TorsoTwin };

// The robot in memory; the same result on every call.
DemoRobot buildDemoRobot(DemoVariant variant = DemoVariant::Standard);

// Binary STL (little-endian) of `mesh`; the 80-byte header reads "sphereguard <solid_name>".
std::string binaryStl(const Mesh& mesh, const std::string& solid_name);

// Writes the URDF and meshes/<link>.stl under `out_dir`, each file atomically; returns the
// paths written, URDF first. Throws sg::Error(Io) when a file cannot be written.
std::vector<std::filesystem::path> writeDemoRobot(const std::filesystem::path& out_dir,
                                                  DemoVariant variant = DemoVariant::Standard);

}  // namespace sg::robot

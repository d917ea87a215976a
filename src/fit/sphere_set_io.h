#pragma once
// Sphere sets on disk: our own spheres.yaml (link → spheres, what `fit` writes until the
// control-point YAML takes over), cuRobo's collision_spheres and spherized URDFs (read, for
// `compare`), and metrics.json.
#include <filesystem>
#include <string>
#include <string_view>

#include "sphereguard/fit/sphere_set.h"

namespace sg::fit {

enum class SphereSetFormat { Ours, Curobo, Urdf, Xrdf };
SphereSetFormat parseSphereSetFormat(const std::string& name);  // "ours" | "curobo" | "urdf" | "xrdf"; throws Usage

// Our spheres.yaml text: deterministic (fixed precision; radii rounded up so that what
// was covered stays covered).
std::string sphereSetYaml(const SphereSet& set);
SphereSet readOurSpheres(const std::filesystem::path& path);
// The same from text already read (`file` names it in errors).
SphereSet readOurSpheresText(const std::string& text, const std::string& file);
// cuRobo robot config (robot_cfg.kinematics.collision_spheres, inline or as a path to a
// spheres file) or a bare spheres file (collision_spheres at the top). Centers in link frames.
SphereSet readCuroboSpheres(const std::filesystem::path& path);
// An XRDF (cuRobo / Isaac Sim): the spheres of the geometry group its collision section names.
SphereSet readXrdfSpheres(const std::filesystem::path& path);
// A URDF whose links carry <collision><geometry><sphere/></geometry></collision> elements.
SphereSet readUrdfSpheres(const std::filesystem::path& path);
SphereSet readSphereSet(const std::filesystem::path& path, SphereSetFormat format);

// metrics.json: {"links": {LINK: {metric: value, ...}}, "total": {...}}, names as DESIGN.md §2.2.
// With `spheres_yaml` (the text of the spheres.yaml it describes) it also records that
// text's SHA-256 as "spheres_yaml_sha256": the two files are renamed into place one after
// the other, and a run killed between the renames must not pair new metrics with old spheres.
std::string metricsJson(const SphereSet& set, std::string_view spheres_yaml = {});
// Fills each link's (and the total's) metrics from a metrics.json that `fit` wrote beside
// its spheres.yaml; links it does not list keep theirs. When `spheres_yaml` is given and the
// file records the SHA-256 of another spheres.yaml, nothing is read and false is returned
// (the caller says so). Throws sg::Error(Io) naming the file when it is not such a file.
bool readMetricsJson(const std::filesystem::path& path, SphereSet& set, std::string_view spheres_yaml = {});

// fit's outputs: DIR/metrics.json, then DIR/spheres.yaml. Each file is atomic, the pair is
// not: metrics.json goes first and records the SHA-256 of the spheres.yaml it belongs to, so
// a run killed between the two renames leaves new metrics beside old spheres, which the
// readers notice (and ignore, saying so). (The control-point YAML is `export`'s.)
void writeFitOutputs(const std::filesystem::path& dir, const SphereSet& set);

}  // namespace sg::fit

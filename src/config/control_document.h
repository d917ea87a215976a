#pragma once
// The control-point YAML as the tools hold it: the model the runtime needs (ControlModel,
// control_model.h) plus the file's metadata, which only the tools read: where the model came
// from (URDF, robot config, package folders, the sources' hash), which geometry the spheres
// cover, how well they fit it, and the rotations and axes as the file wrote them (for exact
// round trips). Not installed: a robot controller reads a ControlModel (readControlYaml).
//
// A document is a model (it derives from it), so every function that needs only the model
// takes either; handing a document to the runtime drops the metadata, which is the point.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/config/sphere_metrics.h"

namespace sg::config {

// A link's metrics as the YAML records them: the fit's (SphereMetrics) but its volumes and
// area, which only totals need.
struct LinkMetrics : SphereMetrics {
  std::string link;
};

// The rpy a file gave for a rotation. Rotations are held as matrices, and rpy → matrix →
// rpy is not bit-exact in floating point, so the reader keeps what it read and the writer
// prints it again whenever the matrix is still exactly the one it produced.
struct RpyAsRead {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d rpy;
};

// A joint axis as a file gave it (kin::Chain keeps axes normalized, which is not
// idempotent bit for bit); same use as RpyAsRead.
struct AxisAsRead {
  Eigen::Vector3d normalized;
  Eigen::Vector3d as_read;
};

struct ControlDocument : ControlModel {
  ControlDocument() = default;
  /// A document of a model alone: no sources, no metrics (the writer writes them empty).
  explicit ControlDocument(ControlModel model) : ControlModel(std::move(model)) {}

  std::string urdf;                  // the URDF it came from: relative to this file's folder (older files: as given to fit)
  std::string robot_config;          // the robot config it was built with ("" = none), relative like urdf
  std::vector<std::pair<std::string, std::string>> package_dirs;  // --package-dir PKG → DIR the meshes needed
  std::string source_hash;           // hash of the URDF and every mesh used ("sha256:...", see source_hash.h)
  std::vector<std::string> source_files;  // the hashed files, relative to the URDF's folder (URDF first)
  std::string geometry = "collision";  // collision | visual: what the spheres cover
  std::vector<LinkMetrics> metrics;  // per link, as the fit measured them (may be empty)
  std::vector<RpyAsRead> rpy_as_read;    // filled by the reader, used by the writer (exact round trips)
  std::vector<AxisAsRead> axes_as_read;  // same
};

// Reads and validates a control-point YAML file, metadata and all (the checks of
// control_yaml.h). Throws sg::Error(Io) when the file cannot be read and
// sg::Error(ControlYaml) when it is not a valid control-point YAML.
ControlDocument readControlDocument(const std::filesystem::path& path);

// The same from text; `file_label` is the name errors give the file.
ControlDocument parseControlDocument(std::string_view text, const std::string& file_label);

// The YAML text of `document` (deterministic key order, shortest round-trip numbers).
// write → read → write gives the same bytes.
std::string toControlYamlText(const ControlDocument& document);

// Validates `document` (as the reader would) and writes it atomically. Throws
// sg::Error(ControlYaml) for an invalid document, sg::Error(Io) when it cannot write.
void writeControlYaml(const std::filesystem::path& path, const ControlDocument& document);

}  // namespace sg::config

#pragma once
/// @file
/// Reading and writing the control-point YAML (format "sphereguard-control-points",
/// version 1; the schema is docs/control_points.md).
///
/// The reader is strict: an unknown, missing or mistyped key, a non-finite number, a
/// non-positive radius, a negative margin, a frame index out of range, a sphere on a link
/// outside its arm, list lengths that disagree with the arm's joint count, or another format
/// or version are all rejected with sg::Error(ControlYaml) whose message names the file,
/// the line and the element: "spheres.yaml: line 42: arms.left.spheres[3].radius: must be > 0".
/// Only the controller parameters have defaults (the ones of ControllerParameters).
///
/// This header is the runtime's: it reads the model a robot controller needs. The tools read
/// and write the whole file, metadata and all, with control_document.h.
#include <filesystem>
#include <string>
#include <string_view>

#include "sphereguard/config/control_model.h"

namespace sg::config {

/// Reads and validates a control-point YAML file (the whole file, metadata included, is
/// checked) and returns the model the runtime needs. Throws sg::Error(Io) when the file cannot
/// be read and sg::Error(ControlYaml) when it is not a valid control-point YAML.
ControlModel readControlYaml(const std::filesystem::path& path);

/// The same from text; `file_label` is the name errors give the file.
ControlModel parseControlYaml(std::string_view text, const std::string& file_label);

/// The controller mode of a YAML name (controllerModeName's); false for an unknown name.
bool parseControllerMode(std::string_view name, ControllerMode& mode);
/// The yield rule of a YAML name (yieldRuleName's); false for an unknown name.
bool parseYieldRule(std::string_view name, YieldRule& rule);

}  // namespace sg::config

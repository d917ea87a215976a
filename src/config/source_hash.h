#pragma once
// The fingerprint of the files a control-point YAML was built from (the URDF and the mesh
// files of the fitted geometry), so a YAML that no longer matches its robot is noticed.
//
// Definition (docs/control_points.md): the files are listed by their path relative to the
// URDF's folder ('/' separators), the URDF first, then the others sorted by that path
// without duplicates. The manifest is one line per file, "<sha256 of its bytes>  <path>\n",
// as sha256sum prints it; the hash is "sha256:" + the SHA-256 of the manifest.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/config/control_document.h"

namespace sg::config {

struct SourceFiles {
  std::vector<std::string> relative_paths;  // URDF first, then sorted; what the YAML stores
  std::string hash;                         // "sha256:<64 hex digits>"
};

// Hashes `urdf` and `other_files` (absolute or relative to the working folder). Throws
// sg::Error(Io) naming a file that cannot be read.
SourceFiles hashSourceFiles(const std::filesystem::path& urdf, const std::vector<std::filesystem::path>& other_files);

// Recomputes the hash of `model`'s source files: the URDF is `urdf_override` when given,
// else model.urdf; the other files are model.source_files (after the first) resolved
// against the URDF's folder. Returns a one-line warning when the hash no longer matches,
// when a file cannot be read, or when the model records no hash; nullopt when it matches.
std::optional<std::string> checkSourceHash(const ControlDocument& model, const std::filesystem::path& urdf_override = {});

// checkSourceHash, but a mismatch throws sg::Error(HashMismatch) (the --strict-hash use).
void requireSourceHash(const ControlDocument& model, const std::filesystem::path& urdf_override = {});

}  // namespace sg::config

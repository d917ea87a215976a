#pragma once
// A spherized URDF: the source URDF with every fitted link's <collision> elements replaced
// by its spheres (<sphere> primitives at <origin xyz>), as foam and VAMP produce them. The
// rest of the file is kept byte for byte (kinematics, visuals, comments), so the result has
// the same joints as the source. Plain text processing: the runtime library takes no XML
// dependency for this.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/config/link_spheres.h"

namespace sg::config {

struct SpherizeOptions {
  // Links with collision geometry but no spheres lose it (false: tools that want spheres
  // only, such as VAMP's code generator, refuse anything else) or keep it (true).
  bool keep_unfitted_collisions = false;
  // When set, relative mesh filenames (no "scheme://") are rewritten from `source_folder`
  // to `output_folder`, so the spherized URDF still finds its visual meshes elsewhere.
  std::filesystem::path source_folder;
  std::filesystem::path output_folder;
};

struct SpherizedUrdf {
  std::string text;
  std::vector<std::string> unfitted_links;  // URDF links with <collision> elements that got no spheres
};

// Throws sg::Error(Urdf, file_label, ...) when the text is not a URDF it can process or a
// sphere link is not one of its links.
SpherizedUrdf spherizeUrdf(std::string_view urdf_text, const std::vector<LinkSphereList>& links,
                           const std::string& file_label, const SpherizeOptions& options = {});

// Reads `source_urdf`, spherizes it with `links` (each URDF link's spheres in its own frame)
// and writes it atomically to `output`, mesh paths rewritten for the output's folder.
// Returns the links with collision geometry that got no spheres.
std::vector<std::string> writeSpherizedUrdf(const std::filesystem::path& output, const std::filesystem::path& source_urdf,
                                            const std::vector<LinkSphereList>& links, bool keep_unfitted_collisions);

}  // namespace sg::config

#pragma once
// What the report's provenance block says about the run: the command line as typed, the
// build, the date. main() records the command line; report writers add the inputs.
#include <filesystem>
#include <string>

#include "fit/sphere_set.h"
#include "report/provenance.h"

namespace sg::cli {

void recordCommandLine(int argc, char** argv);

// Command line, version (with the commit the build was configured from) and the date now.
report::Provenance runProvenance();

// The URDF's path and SHA-256 (hash "" when the file cannot be read).
void addUrdf(report::Provenance& provenance, const std::filesystem::path& urdf);

// The warnings a sphere set carries: links whose inside tests used the convex hull, links
// left without spheres, and the fit's notes.
std::vector<std::string> sphereSetWarnings(const fit::SphereSet& spheres);

}  // namespace sg::cli

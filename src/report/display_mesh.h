#pragma once
// A lighter copy of a mesh for display (the 3D viewer): vertices clustered on a grid whose
// cell grows until at most `max_triangles` remain. Shapes keep their outline at the cell's
// resolution; thin features below it collapse, which a picture can afford and a fit cannot.
#include <cstddef>

#include "sphereguard/robot/mesh.h"

namespace sg::report {

robot::Mesh decimateForDisplay(const robot::Mesh& mesh, size_t max_triangles);

}  // namespace sg::report

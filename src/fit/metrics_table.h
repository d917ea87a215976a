#pragma once
// Sphere-set metrics as the commands print them: fixed-width text tables (fit's per-link
// table, compare's ours-beside-theirs table) and fit's one line per fitted link.
#include <string>

#include "sphereguard/fit/sphere_set.h"

namespace sg::fit {

// Per link and total: n, coverage, worst and certified gap, volume and excess ratio,
// protrusion, certification growth, fit time.
std::string metricsTable(const SphereSet& set);

// Link by link, ours (when given) beside theirs: n, coverage, worst gap, excess, protrusion;
// "-" where a set has no spheres on the link. Ours' links first, then theirs' others.
std::string comparisonTable(const SphereSet* ours, const SphereSet& theirs);

// "  LINK   n= 8  excess 0.314  coverage 100.00%  1.62 s  (note)": fit's progress line.
std::string linkProgressLine(const LinkSpheres& link);

}  // namespace sg::fit

#pragma once
// The picture of one link: its geometry in three orthographic views (one scale for all),
// each candidate sphere set drawn over it in its own row (the paper's cylinder model above
// the optimized fit), the set's metrics beside it, and the two things to look at marked —
// the worst uncovered surface point and the sphere that sticks out farthest.
#include <string>
#include <vector>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/report/canvas.h"
#include "sphereguard/report/link_findings.h"
#include "sphereguard/robot/mesh.h"

namespace sg::report {

struct LinkFigureRow {
  std::string label;              // "cylinder model", "optimized"
  Color accent{31, 119, 180};
  std::vector<fit::Sphere> spheres;  // in the link frame
  fit::Metrics metrics;
  bool has_metrics = false;       // metrics were evaluated (else only the findings are shown)
  LinkFindings findings;
};

struct LinkFigure {
  std::string link;
  std::string subtitle;           // "collision geometry, link frame"
  const robot::Mesh* mesh = nullptr;  // in the link frame; not owned
  std::vector<LinkFigureRow> rows;
};

// The texts of the marks in the views. They give the panel's figures (the evaluated metrics)
// when the row has them, so that a label and its panel never disagree; the findings, which
// sample the same quantities less densely, only place the marks.
std::string protrusionTag(const LinkFigureRow& row);  // "+66.8 mm"
std::string gapTag(const LinkFigureRow& row);         // "gap 1.2 mm"

// About 220 + 3·(view_px + 12) pixels wide.
Image renderLinkFigure(const LinkFigure& figure, int view_px = 330);

}  // namespace sg::report

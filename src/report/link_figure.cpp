#include "sphereguard/report/link_figure.h"

#include <algorithm>
#include <cmath>

#include "sphereguard/report/format.h"
#include "sphereguard/report/renderer.h"
#include "sphereguard/report/style.h"

namespace sg::report {
namespace {

constexpr int kLeftColumn = 232;
constexpr int kGap = 12;
constexpr int kHeader = 62;
constexpr int kViewLabel = 26;
constexpr View kViews[] = {View::Front, View::Side, View::Top};

void drawMetricLine(Image& image, int x, int y, int width, const std::string& name, const std::string& value,
                    Color value_color = style::kInk) {
  drawText(image, name, x, y, Anchor::Left, style::kNote);
  TextStyle v = style::kLabel;
  v.color = value_color;
  drawText(image, value, x + width, y, Anchor::Right, v);
}

// Text beside a marker, kept inside the view and on a light backing.
void drawTag(Image& view, const Eigen::Vector2d& at, const std::string& text, Color color) {
  TextStyle s = style::kTick;
  s.color = color.scaled(0.85);
  s.font = Font::Bold;
  const TextExtent e = measureText(text, s);
  double x = at.x() + 10, y = at.y() - 10 - e.height;
  if (x + e.width > view.width - 4) x = at.x() - 10 - e.width;
  if (y < 4) y = at.y() + 10;
  x = std::clamp(x, 4.0, std::max(4.0, view.width - 4.0 - e.width));
  fillRect(view, x - 3, y - 3, x + e.width + 3, y + e.height + e.descent + 2, style::kBackground, 0.8);
  drawText(view, text, x, y, Anchor::TopLeft, s);
}

Image renderRowView(const robot::Mesh& mesh, const LinkFigureRow& row, const OrthoCamera& camera) {
  Scene scene;
  scene.meshes.push_back({&mesh, Eigen::Isometry3d::Identity(), style::kMesh});
  const int worst = row.findings.protrusion > LinkFindings::kCoverageTolerance ? row.findings.most_protruding : -1;
  for (size_t i = 0; i < row.spheres.size(); ++i) {
    SceneSphere s;
    s.center = row.spheres[i].center;
    s.radius = row.spheres[i].radius;
    s.color = style::sphereColor(static_cast<int>(i));
    s.fill_alpha = 0.18;
    if (static_cast<int>(i) == worst) {
      s.outline_color = style::kProblem;
      s.outline_width = 3.0;
    }
    scene.spheres.push_back(s);
  }
  Image view = renderView(scene, camera);
  if (worst >= 0) {
    const Eigen::Vector2d a = camera.toPixel(row.findings.protrusion_point);
    const Eigen::Vector2d b = camera.toPixel(row.findings.protrusion_foot);
    drawLine(view, a, b, style::kProblem, 2);
    drawMarker(view, a, Marker::Circle, 7, style::kProblem);
    drawTag(view, a, protrusionTag(row), style::kProblem);
  }
  if (row.findings.uncovered()) {
    const Eigen::Vector2d p = camera.toPixel(row.findings.worst_gap_point);
    drawCircle(view, p, 9, style::kHighlight, 2);
    drawMarker(view, p, Marker::Cross, 9, style::kHighlight);
    drawTag(view, p, gapTag(row), style::kHighlight);
  }
  drawRect(view, 0, 0, view.width - 1, view.height - 1, style::kPanelBorder, 1);
  return view;
}

void drawRowSummary(Image& image, const LinkFigureRow& row, int x, int y, int height) {
  TextStyle title = style::kSubtitle;
  title.color = row.accent;
  drawText(image, row.label, x, y + 4, Anchor::TopLeft, title);
  const int w = kLeftColumn - 30;
  int line = y + 46;
  const int step = 24;
  const fit::Metrics& m = row.metrics;
  drawMetricLine(image, x, line, w, "spheres", std::to_string(row.spheres.size()));
  line += step;
  if (row.has_metrics) {
    drawMetricLine(image, x, line, w, "surface coverage", formatPercent(m.surface_coverage),
                   m.surface_coverage < 1.0 ? style::kProblem : style::kInk);
    line += step;
    drawMetricLine(image, x, line, w, "gap max", formatMillimeters(m.gap_max),
                   m.gap_max > LinkFindings::kCoverageTolerance ? style::kProblem : style::kInk);
    line += step;
    drawMetricLine(image, x, line, w, "excess ratio", formatFixed(m.excess_ratio, 3));
    line += step;
    drawMetricLine(image, x, line, w, "volume ratio", formatFixed(m.volume_ratio, 3));
    line += step;
    drawMetricLine(image, x, line, w, "protrusion max", formatMillimeters(m.protrusion_max));
    line += step;
  } else {
    drawMetricLine(image, x, line, w, "metrics", "not evaluated", style::kMutedInk);
    line += step;
  }
  // What the marks in the views mean.
  line += 10;
  drawLine(image, {double(x), line - 12.0}, {double(x + w), line - 12.0}, style::kGrid, 1);
  if (row.findings.uncovered()) {
    drawCircle(image, {x + 8.0, double(line)}, 7, style::kHighlight, 2);
    drawMarker(image, {x + 8.0, double(line)}, Marker::Cross, 7, style::kHighlight);
    drawText(image, "worst uncovered point", x + 24, line, Anchor::Left, style::kNote);
  } else {
    TextStyle ok = style::kNote;
    ok.color = style::kGood;
    drawMarker(image, {x + 8.0, double(line)}, Marker::Circle, 9, style::kGood);
    drawText(image, "surface samples covered", x + 24, line, Anchor::Left, ok);
  }
  line += step;
  if (row.findings.protrusion > LinkFindings::kCoverageTolerance) {
    drawCircle(image, {x + 8.0, double(line)}, 7, style::kProblem, 3);
    drawText(image, "sticks out farthest", x + 24, line, Anchor::Left, style::kNote);
  }
  (void)height;
}

}  // namespace

std::string protrusionTag(const LinkFigureRow& row) {
  return "+" + formatMillimeters(row.has_metrics ? row.metrics.protrusion_max : row.findings.protrusion);
}

std::string gapTag(const LinkFigureRow& row) {
  return "gap " + formatMillimeters(row.has_metrics ? row.metrics.gap_max : row.findings.worst_gap);
}

Image renderLinkFigure(const LinkFigure& figure, int view_px) {
  static const robot::Mesh kEmpty;
  const robot::Mesh& mesh = figure.mesh != nullptr ? *figure.mesh : kEmpty;

  // One scale and one centre for every view of every row, so the rows compare directly.
  Eigen::AlignedBox3d bounds = mesh.bounds();
  for (const auto& row : figure.rows)
    for (const auto& s : row.spheres) {
      bounds.extend(s.center + Eigen::Vector3d::Constant(s.radius));
      bounds.extend(s.center - Eigen::Vector3d::Constant(s.radius));
    }
  double scale = std::numeric_limits<double>::infinity();
  for (View v : kViews) scale = std::min(scale, OrthoCamera::fitScale(v, bounds, view_px, view_px, 34));
  const Eigen::Vector3d center = bounds.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(bounds.center());

  const int rows = std::max<int>(1, static_cast<int>(figure.rows.size()));
  const int row_h = kViewLabel + view_px + kGap;
  const int width = kLeftColumn + 3 * (view_px + kGap) + kGap;
  const int height = kHeader + rows * row_h + kGap;
  Image image(width, height, style::kBackground);

  drawText(image, figure.link, 18, 14, Anchor::TopLeft, style::kTitle);
  const int title_w = measureText(figure.link, style::kTitle).width;
  drawText(image, figure.subtitle, 18 + title_w + 16, 20, Anchor::TopLeft, style::kNote);
  drawLine(image, {18.0, kHeader - 12.0}, {width - 18.0, kHeader - 12.0}, style::kPanelBorder, 1);

  for (int r = 0; r < static_cast<int>(figure.rows.size()); ++r) {
    const LinkFigureRow& row = figure.rows[r];
    const int y = kHeader + r * row_h;
    drawRowSummary(image, row, 18, y + kViewLabel, view_px);
    for (int v = 0; v < 3; ++v) {
      const int x = kLeftColumn + v * (view_px + kGap);
      drawText(image, viewLabel(kViews[v]), x + 2, y + kViewLabel - 6, Anchor::BottomLeft, style::kLabel);
      const OrthoCamera camera(kViews[v], center, scale, view_px, view_px);
      paste(image, renderRowView(mesh, row, camera), x, y + kViewLabel);
    }
  }
  return image;
}

}  // namespace sg::report

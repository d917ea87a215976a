#include "sphereguard/report/robot_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sphereguard/report/style.h"

namespace sg::report {

Image renderRobotFigure(const RobotBodies& bodies, const std::map<std::string, Eigen::Isometry3d>& poses,
                        const fit::SphereSet* spheres, const std::string& title, const std::string& subtitle,
                        int view_px) {
  constexpr int kHeader = 62, kLabel = 26, kGap = 12;
  constexpr View kViews[] = {View::Front, View::Side, View::Top};
  const Scene scene = bodies.scene(poses, spheres);
  const Eigen::AlignedBox3d bounds = scene.bounds();
  const Eigen::Vector3d center = bounds.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(bounds.center());
  const Eigen::Vector3d size = bounds.isEmpty() ? Eigen::Vector3d::Ones() : Eigen::Vector3d(bounds.sizes());
  // One scale for all three views, as large as the height allows; each view is then only
  // as wide as the robot is in it (a tall arm gets a narrow front view, not a mostly
  // empty square), within a total width budget.
  constexpr double kMargin = 30;
  const int max_total = 3 * view_px + 240;
  double scale = std::numeric_limits<double>::infinity();
  for (View v : kViews)
    scale = std::min(scale, (view_px - 2 * kMargin) / std::max(1e-6, std::abs(viewAxes(v).up.dot(size))));
  auto viewWidth = [&](View v, double s) {
    return static_cast<int>(std::ceil(std::abs(viewAxes(v).right.dot(size)) * s + 2 * kMargin));
  };
  int total = 0;
  for (View v : kViews) total += std::max(view_px / 2, viewWidth(v, scale)) + kGap;
  if (total > max_total) scale *= static_cast<double>(max_total - 3 * kGap - 6 * kMargin) / (total - 3 * kGap - 6 * kMargin);
  std::vector<int> widths;
  for (View v : kViews) widths.push_back(std::clamp(viewWidth(v, scale), view_px / 2, max_total));

  int width = kGap + 6;
  for (int w : widths) width += w + kGap;
  width = std::max(width, 900);
  const int height = kHeader + kLabel + view_px + kGap;
  Image image(width, height, style::kBackground);
  drawText(image, title, 18, 14, Anchor::TopLeft, style::kTitle);
  drawText(image, subtitle, 18 + measureText(title, style::kTitle).width + 16, 20, Anchor::TopLeft, style::kNote);
  drawLine(image, {18.0, kHeader - 12.0}, {width - 18.0, kHeader - 12.0}, style::kPanelBorder, 1);
  int x = kGap + 6;
  for (int v = 0; v < 3; ++v) {
    drawText(image, viewLabel(kViews[v]), x + 2, kHeader + kLabel - 6, Anchor::BottomLeft, style::kLabel);
    Image view = renderView(scene, OrthoCamera(kViews[v], center, scale, widths[v], view_px));
    drawRect(view, 0, 0, view.width - 1, view.height - 1, style::kPanelBorder, 1);
    paste(image, view, x, kHeader + kLabel);
    x += widths[v] + kGap;
  }
  return image;
}

}  // namespace sg::report

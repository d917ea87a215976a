#include "report/robot_figure.h"

#include <limits>

#include "report/style.h"

namespace sg::report {

Image renderRobotFigure(const RobotBodies& bodies, const std::map<std::string, Eigen::Isometry3d>& poses,
                        const fit::SphereSet* spheres, const std::string& title, const std::string& subtitle,
                        int view_px) {
  constexpr int kHeader = 62, kLabel = 26, kGap = 12;
  constexpr View kViews[] = {View::Front, View::Side, View::Top};
  const Scene scene = bodies.scene(poses, spheres);
  const Eigen::AlignedBox3d bounds = scene.bounds();
  double scale = std::numeric_limits<double>::infinity();
  for (View v : kViews) scale = std::min(scale, OrthoCamera::fitScale(v, bounds, view_px, view_px, 30));
  const Eigen::Vector3d center = bounds.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(bounds.center());

  const int width = kGap + 3 * (view_px + kGap) + 6;
  const int height = kHeader + kLabel + view_px + kGap;
  Image image(width, height, style::kBackground);
  drawText(image, title, 18, 14, Anchor::TopLeft, style::kTitle);
  drawText(image, subtitle, 18 + measureText(title, style::kTitle).width + 16, 20, Anchor::TopLeft, style::kNote);
  drawLine(image, {18.0, kHeader - 12.0}, {width - 18.0, kHeader - 12.0}, style::kPanelBorder, 1);
  for (int v = 0; v < 3; ++v) {
    const int x = kGap + 6 + v * (view_px + kGap);
    drawText(image, viewLabel(kViews[v]), x + 2, kHeader + kLabel - 6, Anchor::BottomLeft, style::kLabel);
    Image view = renderView(scene, OrthoCamera(kViews[v], center, scale, view_px, view_px));
    drawRect(view, 0, 0, view.width - 1, view.height - 1, style::kPanelBorder, 1);
    paste(image, view, x, kHeader + kLabel);
  }
  return image;
}

}  // namespace sg::report

#include "sphereguard/report/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "sphereguard/report/style.h"

namespace sg::report {
namespace {

constexpr float kNoDepth = -std::numeric_limits<float>::infinity();

// Key light from the upper left, in front of the object, in view coordinates
// (right, up, toward viewer): faces turned to the viewer stay bright, the rest fall off.
Eigen::Vector3d lightInView() { return Eigen::Vector3d(-0.35, 0.45, 0.82).normalized(); }

std::string formatLength(double meters) {
  const double mm = meters * 1000.0;
  char buffer[32];
  if (mm >= 1.0)
    std::snprintf(buffer, sizeof buffer, "%.0f mm", mm);
  else
    std::snprintf(buffer, sizeof buffer, "%.2g mm", mm);
  return buffer;
}

void drawScaleBar(Image& image, double pixels_per_meter) {
  const double meters = scaleBarMeters(pixels_per_meter, image.width * 0.22);
  const double length = meters * pixels_per_meter;
  const double x0 = 14, y = image.height - 14.5;
  const Color ink = style::kAxis;
  // A light backing keeps the bar readable over spheres and meshes.
  const std::string label = formatLength(meters);
  const TextExtent e = measureText(label, style::kTick);
  const double box_w = std::max(length, double(e.width)) + 12;
  fillRect(image, x0 - 6, y - 11 - e.height - e.descent, x0 - 6 + box_w, y + 8, style::kBackground, 0.7);
  drawLine(image, {x0, y}, {x0 + length, y}, ink, 2);
  drawLine(image, {x0, y - 5}, {x0, y + 4}, ink, 1);
  drawLine(image, {x0 + length, y - 5}, {x0 + length, y + 4}, ink, 1);
  drawText(image, label, x0 + length / 2, y - 7, Anchor::Bottom, style::kTick);
}

void drawAxisTriad(Image& image, const ViewAxes& axes) {
  const double len = 26;
  const Eigen::Vector2d origin(image.width - 42.5, image.height - 16.5);
  auto axisColor = [](const char* name) {
    if (name[0] == 'X') return Color{200, 60, 60};
    if (name[0] == 'Y') return Color{50, 150, 60};
    return Color{50, 90, 200};
  };
  const Eigen::Vector2d right = origin + Eigen::Vector2d(len, 0);
  const Eigen::Vector2d up = origin + Eigen::Vector2d(0, -len);
  const Color rc = axisColor(axes.right_name), uc = axisColor(axes.up_name);
  drawLine(image, origin, right, rc, 2);
  drawLine(image, right, right + Eigen::Vector2d(-6, -4), rc, 2);
  drawLine(image, right, right + Eigen::Vector2d(-6, 4), rc, 2);
  drawLine(image, origin, up, uc, 2);
  drawLine(image, up, up + Eigen::Vector2d(-4, 6), uc, 2);
  drawLine(image, up, up + Eigen::Vector2d(4, 6), uc, 2);
  TextStyle s = style::kTick;
  s.color = rc;
  drawText(image, axes.right_name, right.x() + 4, right.y(), Anchor::Left, s);
  s.color = uc;
  drawText(image, axes.up_name, up.x() + 6, up.y(), Anchor::Left, s);
}

// Draws one sphere's disc at the supersampled resolution, pixel by pixel, so that the disc
// can be depth-tested against the mesh and the box filter anti-aliases its edge.
void drawSphereDisc(Image& image, const DepthBuffer& depth, const OrthoCamera& camera, const SceneSphere& sphere,
                    int supersample) {
  const Eigen::Vector3d c = camera.project(sphere.center);
  const double r = sphere.radius * camera.pixelsPerMeter();
  const double outline = std::max(1.0, sphere.outline_width * supersample);
  const double outer = r + outline / 2;
  const int x0 = std::max(0, static_cast<int>(std::floor(c.x() - outer)));
  const int x1 = std::min(image.width - 1, static_cast<int>(std::ceil(c.x() + outer)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y() - outer)));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::ceil(c.y() + outer)));
  const Color edge = sphere.outline_color.value_or(sphere.color.scaled(0.8));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double dx = x + 0.5 - c.x(), dy = y + 0.5 - c.y();
      const double d = std::sqrt(dx * dx + dy * dy);
      if (d > outer) continue;
      bool hidden = false;
      if (sphere.depth_test) {
        const size_t i = static_cast<size_t>(y) * image.width + x;
        const double dr = std::min(d, r);
        const double front = c.z() + std::sqrt(std::max(0.0, r * r - dr * dr)) / camera.pixelsPerMeter();
        hidden = depth.depth[i] > front;
      }
      const double visibility = hidden ? 0.35 : 1.0;
      if (d >= r - outline / 2) {
        image.set(x, y, image.at(x, y).mix(edge, 0.95 * visibility));
      } else if (d <= r) {
        image.set(x, y, image.at(x, y).mix(sphere.color, sphere.fill_alpha * visibility));
      }
    }
  }
}

void drawSilhouette(Image& image, const DepthBuffer& depth, double depth_jump, int reach) {
  const int w = depth.width, h = depth.height;
  std::vector<uint8_t> edge(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const float z = depth.depth[i];
      if (z == kNoDepth) continue;
      bool is_edge = false;
      for (int k = 1; k <= reach && !is_edge; ++k) {
        const int nx[4] = {x - k, x + k, x, x};
        const int ny[4] = {y, y, y - k, y + k};
        for (int n = 0; n < 4; ++n) {
          if (nx[n] < 0 || ny[n] < 0 || nx[n] >= w || ny[n] >= h) {
            is_edge = true;
            break;
          }
          const float zn = depth.depth[static_cast<size_t>(ny[n]) * w + nx[n]];
          // Only the nearer side of a jump draws the line, so it sits on the front surface.
          if (zn == kNoDepth || z - zn > depth_jump * k) {
            is_edge = true;
            break;
          }
        }
      }
      edge[i] = is_edge;
    }
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (edge[static_cast<size_t>(y) * w + x]) image.set(x, y, image.at(x, y).mix(style::kMeshOutline, 0.85));
}

}  // namespace

ViewAxes viewAxes(View view) {
  switch (view) {
    case View::Front: return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), "X", "Z"};
    case View::Side: return {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), "Y", "Z"};
    case View::Top: return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), "X", "Y"};
  }
  return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), "X", "Z"};
}

std::string viewLabel(View view) {
  switch (view) {
    case View::Front: return "front (X-Z)";
    case View::Side: return "side (Y-Z)";
    case View::Top: return "top (X-Y)";
  }
  return "";
}

OrthoCamera::OrthoCamera(View view, const Eigen::Vector3d& look_at, double pixels_per_meter, int width, int height)
    : view_(view), axes_(viewAxes(view)), look_at_(look_at), scale_(pixels_per_meter), width_(width), height_(height) {}

double OrthoCamera::fitScale(View view, const Eigen::AlignedBox3d& bounds, int width, int height, double margin_px) {
  if (bounds.isEmpty()) return 1000.0;
  const ViewAxes a = viewAxes(view);
  const Eigen::Vector3d size = bounds.sizes();
  const double extent_x = std::max(std::abs(a.right.dot(size)), 1e-6);
  const double extent_y = std::max(std::abs(a.up.dot(size)), 1e-6);
  const double free_x = std::max(1.0, width - 2 * margin_px), free_y = std::max(1.0, height - 2 * margin_px);
  return std::min(free_x / extent_x, free_y / extent_y);
}

OrthoCamera OrthoCamera::fit(View view, const Eigen::AlignedBox3d& bounds, int width, int height, double margin_px) {
  const Eigen::Vector3d center = bounds.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(bounds.center());
  return OrthoCamera(view, center, fitScale(view, bounds, width, height, margin_px), width, height);
}

Eigen::Vector3d OrthoCamera::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d d = world - look_at_;
  return {width_ / 2.0 + axes_.right.dot(d) * scale_, height_ / 2.0 - axes_.up.dot(d) * scale_,
          axes_.toward_viewer.dot(d)};
}

OrthoCamera OrthoCamera::scaledBy(int factor) const {
  return OrthoCamera(view_, look_at_, scale_ * factor, width_ * factor, height_ * factor);
}

Eigen::AlignedBox3d Scene::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& m : meshes) {
    if (m.mesh == nullptr) continue;
    for (const auto& v : m.mesh->vertices) box.extend(m.pose * v);
  }
  for (const auto& s : spheres) {
    box.extend(s.center + Eigen::Vector3d::Constant(s.radius));
    box.extend(s.center - Eigen::Vector3d::Constant(s.radius));
  }
  return box;
}

bool DepthBuffer::covered(int x, int y) const { return depth[static_cast<size_t>(y) * width + x] != kNoDepth; }

int DepthBuffer::coveredCount() const {
  return static_cast<int>(std::count_if(depth.begin(), depth.end(), [](float z) { return z != kNoDepth; }));
}

DepthBuffer rasterize(const Scene& scene, const OrthoCamera& camera, double ambient) {
  DepthBuffer buffer;
  buffer.width = camera.width();
  buffer.height = camera.height();
  const size_t count = static_cast<size_t>(buffer.width) * buffer.height;
  buffer.depth.assign(count, kNoDepth);
  buffer.shade.assign(count, 0.f);
  buffer.mesh_index.assign(count, -1);
  const ViewAxes& axes = camera.axes();
  const Eigen::Vector3d light_view = lightInView();
  const Eigen::Vector3d light = light_view.x() * axes.right + light_view.y() * axes.up + light_view.z() * axes.toward_viewer;

  std::vector<Eigen::Vector3d> projected;
  for (size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const SceneMesh& sm = scene.meshes[mi];
    if (sm.mesh == nullptr) continue;
    projected.resize(sm.mesh->vertices.size());
    for (size_t v = 0; v < projected.size(); ++v) projected[v] = camera.project(sm.pose * sm.mesh->vertices[v]);
    const Eigen::Matrix3d rotation = sm.pose.linear();
    for (const auto& tri : sm.mesh->triangles) {
      const Eigen::Vector3d& a = projected[tri[0]];
      const Eigen::Vector3d& b = projected[tri[1]];
      const Eigen::Vector3d& c = projected[tri[2]];
      // Signed doubled area in image coordinates; both windings are drawn (meshes from the
      // wild are not always consistently oriented, and a report must not show holes).
      const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      if (std::abs(area) < 1e-12) continue;
      const Eigen::Vector3d& wa = sm.mesh->vertices[tri[0]];
      Eigen::Vector3d normal = rotation * (sm.mesh->vertices[tri[1]] - wa).cross(sm.mesh->vertices[tri[2]] - wa);
      const double nn = normal.norm();
      if (nn <= 0) continue;
      normal /= nn;
      const float shade = static_cast<float>(ambient + (1.0 - ambient) * std::abs(normal.dot(light)));
      const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}) - 0.5)));
      const int x1 = std::min(buffer.width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}) - 0.5)));
      const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}) - 0.5)));
      const int y1 = std::min(buffer.height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}) - 0.5)));
      const double inv = 1.0 / area;
      // The sample point sits a hair off the pixel centre, in a direction no edge of a
      // real mesh takes: an edge through a pixel centre then counts the pixel on exactly
      // one side (a fill rule without special cases), so a silhouette is neither one row
      // too wide nor left with cracks between neighbouring triangles.
      for (int y = y0; y <= y1; ++y) {
        const double py = y + 0.5 + 1.3e-6;
        for (int x = x0; x <= x1; ++x) {
          const double px = x + 0.5 + 0.7e-6;
          // Barycentric weights from the edge functions, normalised by the area so that the
          // test is the same for either winding.
          const double w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) * inv;
          const double w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) * inv;
          const double w2 = 1.0 - w0 - w1;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          const float z = static_cast<float>(w0 * a.z() + w1 * b.z() + w2 * c.z());
          const size_t i = static_cast<size_t>(y) * buffer.width + x;
          if (z > buffer.depth[i]) {
            buffer.depth[i] = z;
            buffer.shade[i] = shade;
            buffer.mesh_index[i] = static_cast<int>(mi);
          }
        }
      }
    }
  }
  return buffer;
}

Image renderView(const Scene& scene, const OrthoCamera& camera, const RenderOptions& options) {
  const int ss = std::max(1, options.supersample);
  const OrthoCamera big = camera.scaledBy(ss);
  const DepthBuffer depth = rasterize(scene, big, options.ambient);
  Image image(big.width(), big.height(), options.background);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const size_t i = static_cast<size_t>(y) * image.width + x;
      if (depth.mesh_index[i] < 0) continue;
      image.set(x, y, scene.meshes[depth.mesh_index[i]].color.scaled(depth.shade[i]));
    }
  }
  // A jump of more than ~3 pixels of depth between neighbours is an occluding edge.
  if (options.silhouette) drawSilhouette(image, depth, 3.0 / big.pixelsPerMeter(), std::max(1, ss * 2 / 3));

  std::vector<size_t> order(scene.spheres.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return camera.axes().toward_viewer.dot(scene.spheres[a].center) <
           camera.axes().toward_viewer.dot(scene.spheres[b].center);
  });
  for (size_t i : order) drawSphereDisc(image, depth, big, scene.spheres[i], ss);

  Image out = downsample(image, ss);
  if (options.scale_bar) drawScaleBar(out, camera.pixelsPerMeter());
  if (options.axis_triad) drawAxisTriad(out, camera.axes());
  return out;
}

double scaleBarMeters(double pixels_per_meter, double target_px) {
  const double target_m = target_px / std::max(pixels_per_meter, 1e-9);
  const double decade = std::pow(10.0, std::floor(std::log10(target_m)));
  double best = decade;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (std::abs(f * decade - target_m) < std::abs(best - target_m)) best = f * decade;
  return best;
}

}  // namespace sg::report

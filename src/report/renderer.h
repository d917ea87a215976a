#pragma once
// A small software renderer for the report: orthographic views of triangle meshes, shaded
// with a z-buffer (Lambert + ambient), and spheres drawn over them as translucent discs.
// In an orthographic projection a sphere's silhouette is a circle of the sphere's radius
// around its projected centre, so the discs are exact, not an approximation.
//
// Views (right-handed, never mirrored; image x to the right, image y down):
//   front: looking along +Y (camera on the −Y side), image right = +X, image up = +Z
//   side:  looking along −X (camera on the +X side), image right = +Y, image up = +Z
//   top:   looking along −Z (camera above),          image right = +X, image up = +Y
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/report/canvas.h"
#include "sphereguard/robot/mesh.h"

namespace sg::report {

enum class View { Front, Side, Top };

struct ViewAxes {
  Eigen::Vector3d right;          // world direction of image +x
  Eigen::Vector3d up;             // world direction of image −y
  Eigen::Vector3d toward_viewer;  // right × up: larger depth is nearer the viewer
  const char* right_name;         // "X"
  const char* up_name;            // "Z"
};

ViewAxes viewAxes(View view);
std::string viewLabel(View view);  // "front (X-Z)"

class OrthoCamera {
 public:
  // `look_at` lands on the image centre; `pixels_per_meter` is the drawing scale.
  OrthoCamera(View view, const Eigen::Vector3d& look_at, double pixels_per_meter, int width, int height);

  // Largest scale at which `bounds` fits the image with `margin_px` left free on every side.
  static double fitScale(View view, const Eigen::AlignedBox3d& bounds, int width, int height, double margin_px);
  // Centred on `bounds` at fitScale().
  static OrthoCamera fit(View view, const Eigen::AlignedBox3d& bounds, int width, int height, double margin_px);

  // (image x, image y, depth [m]); pixel (i, j) has its centre at (i + 0.5, j + 0.5).
  Eigen::Vector3d project(const Eigen::Vector3d& world) const;
  Eigen::Vector2d toPixel(const Eigen::Vector3d& world) const { return project(world).head<2>(); }

  View view() const { return view_; }
  const ViewAxes& axes() const { return axes_; }
  double pixelsPerMeter() const { return scale_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const Eigen::Vector3d& lookAt() const { return look_at_; }
  // The same view on an image `factor` times larger (the supersampled raster).
  OrthoCamera scaledBy(int factor) const;

 private:
  View view_;
  ViewAxes axes_;
  Eigen::Vector3d look_at_;
  double scale_;
  int width_, height_;
};

struct SceneMesh {
  const robot::Mesh* mesh = nullptr;  // not owned: must outlive the render call
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // mesh frame → world
  Color color{176, 186, 198};
};

struct SceneSphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // world
  double radius = 0;
  Color color{31, 119, 180};
  double fill_alpha = 0.22;
  double outline_width = 1.5;  // final-image pixels
  std::optional<Color> outline_color;  // default: a darker shade of `color`
  // Parts of the disc behind the mesh are drawn faintly instead of over it.
  bool depth_test = false;
};

struct Scene {
  std::vector<SceneMesh> meshes;
  std::vector<SceneSphere> spheres;
  Eigen::AlignedBox3d bounds() const;  // of mesh vertices and sphere extents
};

struct RenderOptions {
  int supersample = 3;       // anti-aliasing: render k× larger, box-filter down
  Color background{247, 248, 250};
  double ambient = 0.32;     // shade = ambient + (1 − ambient)·|n·l|
  bool silhouette = true;    // dark outline where the mesh ends or a surface occludes another
  bool scale_bar = true;     // bar in mm, bottom left
  bool axis_triad = true;    // the view's two axes, bottom right
};

// z-buffer of the meshes alone at the camera's resolution: depth at each pixel centre
// covered by a triangle (−inf elsewhere) and the Lambert shade there.
struct DepthBuffer {
  int width = 0, height = 0;
  std::vector<float> depth;
  std::vector<float> shade;
  std::vector<int> mesh_index;  // which SceneMesh is visible (−1 none)
  bool covered(int x, int y) const;
  int coveredCount() const;
};

DepthBuffer rasterize(const Scene& scene, const OrthoCamera& camera, double ambient = 0.32);

// The shaded view, spheres over the meshes (far spheres first), scale bar and axis triad.
Image renderView(const Scene& scene, const OrthoCamera& camera, const RenderOptions& options = {});

// Length of a scale bar for this drawing scale: a 1-2-5 number of mm about `target_px` long.
double scaleBarMeters(double pixels_per_meter, double target_px);

}  // namespace sg::report

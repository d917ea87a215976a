#pragma once
// The report's image type and the few drawing primitives every picture is made of. Plain
// types only: OpenCV draws behind these functions (in canvas.cpp), so the headers of the
// report stay free of it.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sg::report {

struct Color {
  uint8_t r = 0, g = 0, b = 0;
  // Linear mix: t = 0 gives *this, t = 1 gives `other`.
  Color mix(Color other, double t) const;
  Color scaled(double factor) const;  // brightness, clamped
  bool operator==(const Color&) const = default;
};

// 8-bit RGB raster, rows top to bottom. Pixel (x, y) covers [x, x+1) × [y, y+1).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> bgr;  // width·height·3 bytes, OpenCV's channel order

  Image() = default;
  Image(int width, int height, Color fill);
  bool empty() const { return width <= 0 || height <= 0; }
  Color at(int x, int y) const;
  void set(int x, int y, Color c);
  uint8_t* row(int y) { return bgr.data() + static_cast<size_t>(y) * width * 3; }
  const uint8_t* row(int y) const { return bgr.data() + static_cast<size_t>(y) * width * 3; }
};

enum class Font { Regular, Bold };  // Hershey simplex / duplex
enum class Anchor { TopLeft, Top, TopRight, Left, Center, Right, BottomLeft, Bottom, BottomRight };

struct TextStyle {
  double scale = 0.5;
  Color color{40, 40, 40};
  Font font = Font::Regular;
  int thickness = 1;
};

struct TextExtent {
  int width = 0;
  int height = 0;  // cap height above the baseline
  int descent = 0; // below the baseline
};

TextExtent measureText(const std::string& text, const TextStyle& style);
// Draws `text` with its bounding box anchored at (x, y); returns the box's left/top corner.
Eigen::Vector2i drawText(Image& image, const std::string& text, double x, double y, Anchor anchor,
                         const TextStyle& style);
// Text running bottom to top (y-axis labels), centered at (x, y).
void drawTextVertical(Image& image, const std::string& text, double x, double y, const TextStyle& style);

enum class LineStyle { Solid, Dashed, Dotted };

void drawLine(Image& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, Color color, int width = 1,
              LineStyle style = LineStyle::Solid);
void drawPolyline(Image& image, const std::vector<Eigen::Vector2d>& points, Color color, int width = 1,
                  LineStyle style = LineStyle::Solid);
void fillRect(Image& image, double x0, double y0, double x1, double y1, Color color, double alpha = 1.0);
void drawRect(Image& image, double x0, double y0, double x1, double y1, Color color, int width = 1);
void fillCircle(Image& image, const Eigen::Vector2d& center, double radius, Color color, double alpha = 1.0);
void drawCircle(Image& image, const Eigen::Vector2d& center, double radius, Color color, int width = 1);

enum class Marker { Circle, Square, Diamond, Cross, Plus, Star, TriangleUp };
// A filled marker with a darker outline (Cross/Plus are strokes), `size` its diameter in pixels.
void drawMarker(Image& image, const Eigen::Vector2d& center, Marker marker, double size, Color color);

// Copies `src` into `dst` with its top-left corner at (x, y), clipped to dst.
void paste(Image& dst, const Image& src, int x, int y);
// Box-filter downsampling by an integer factor (the renderer's anti-aliasing).
Image downsample(const Image& src, int factor);

std::string encodePng(const Image& image);
Image decodePng(const std::string& bytes);  // throws sg::Error(Io) when not an image
// PNG written through sg::writeFileAtomically.
void writePng(const std::filesystem::path& path, const Image& image);

}  // namespace sg::report

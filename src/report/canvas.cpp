#include "sphereguard/report/canvas.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"

namespace sg::report {
namespace {

// OpenCV's drawing functions take fixed-point coordinates: 4 fractional bits keep
// anti-aliased lines and circles at their true sub-pixel position.
constexpr int kShift = 4;
constexpr double kOne = 1 << kShift;

cv::Mat wrap(Image& image) { return cv::Mat(image.height, image.width, CV_8UC3, image.bgr.data()); }
cv::Mat wrap(const Image& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.bgr.data()));
}
cv::Scalar scalar(Color c) { return cv::Scalar(c.b, c.g, c.r); }
cv::Point fixed(const Eigen::Vector2d& p) {
  return cv::Point(static_cast<int>(std::lround(p.x() * kOne)), static_cast<int>(std::lround(p.y() * kOne)));
}
int cvFont(Font font) { return font == Font::Bold ? cv::FONT_HERSHEY_DUPLEX : cv::FONT_HERSHEY_SIMPLEX; }

// Region of `image` that a shape with this bounding box touches, or an empty rect.
cv::Rect clippedRect(const Image& image, double x0, double y0, double x1, double y1) {
  const int ix0 = std::max(0, static_cast<int>(std::floor(std::min(x0, x1))));
  const int iy0 = std::max(0, static_cast<int>(std::floor(std::min(y0, y1))));
  const int ix1 = std::min(image.width, static_cast<int>(std::ceil(std::max(x0, x1))) + 1);
  const int iy1 = std::min(image.height, static_cast<int>(std::ceil(std::max(y0, y1))) + 1);
  if (ix1 <= ix0 || iy1 <= iy0) return {};
  return cv::Rect(ix0, iy0, ix1 - ix0, iy1 - iy0);
}

// Splits a polyline into the visible pieces of a dash pattern (lengths in pixels).
std::vector<std::vector<Eigen::Vector2d>> dashPieces(const std::vector<Eigen::Vector2d>& points, double on,
                                                     double off) {
  std::vector<std::vector<Eigen::Vector2d>> pieces;
  if (points.size() < 2) return pieces;
  const double period = on + off;
  double phase = 0;  // arc length within the current period
  std::vector<Eigen::Vector2d> current{points.front()};
  for (size_t i = 1; i < points.size(); ++i) {
    Eigen::Vector2d a = points[i - 1];
    const Eigen::Vector2d b = points[i];
    double remaining = (b - a).norm();
    const Eigen::Vector2d dir = remaining > 0 ? Eigen::Vector2d((b - a) / remaining) : Eigen::Vector2d::Zero();
    while (remaining > 0) {
      const bool drawing = phase < on;
      const double to_switch = drawing ? on - phase : period - phase;
      const double step = std::min(to_switch, remaining);
      a += dir * step;
      remaining -= step;
      phase += step;
      if (drawing) current.push_back(a);
      if (phase >= period - 1e-12) phase = 0;
      const bool now_drawing = phase < on;
      if (drawing && !now_drawing) {
        if (current.size() >= 2) pieces.push_back(current);
        current.clear();
      } else if (!drawing && now_drawing) {
        current = {a};
      }
    }
  }
  if (current.size() >= 2) pieces.push_back(current);
  return pieces;
}

}  // namespace

Color Color::mix(Color other, double t) const {
  auto lerp = [t](uint8_t a, uint8_t b) {
    return static_cast<uint8_t>(std::clamp(std::lround(a + (b - a) * t), 0L, 255L));
  };
  return {lerp(r, other.r), lerp(g, other.g), lerp(b, other.b)};
}

Color Color::scaled(double factor) const {
  auto s = [factor](uint8_t v) { return static_cast<uint8_t>(std::clamp(std::lround(v * factor), 0L, 255L)); };
  return {s(r), s(g), s(b)};
}

Image::Image(int w, int h, Color fill) : width(w), height(h), bgr(static_cast<size_t>(w) * h * 3) {
  for (size_t i = 0; i < bgr.size(); i += 3) {
    bgr[i] = fill.b;
    bgr[i + 1] = fill.g;
    bgr[i + 2] = fill.r;
  }
}

Color Image::at(int x, int y) const {
  const uint8_t* p = row(y) + x * 3;
  return {p[2], p[1], p[0]};
}

void Image::set(int x, int y, Color c) {
  uint8_t* p = row(y) + x * 3;
  p[0] = c.b;
  p[1] = c.g;
  p[2] = c.r;
}

TextExtent measureText(const std::string& text, const TextStyle& style) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cvFont(style.font), style.scale, style.thickness, &baseline);
  return {size.width, size.height, baseline};
}

Eigen::Vector2i drawText(Image& image, const std::string& text, double x, double y, Anchor anchor,
                         const TextStyle& style) {
  const TextExtent e = measureText(text, style);
  const int total_h = e.height + e.descent;
  double left = x, top = y;
  switch (anchor) {
    case Anchor::Top: case Anchor::Center: case Anchor::Bottom: left = x - e.width / 2.0; break;
    case Anchor::TopRight: case Anchor::Right: case Anchor::BottomRight: left = x - e.width; break;
    default: break;
  }
  switch (anchor) {
    case Anchor::Left: case Anchor::Center: case Anchor::Right: top = y - total_h / 2.0; break;
    case Anchor::BottomLeft: case Anchor::Bottom: case Anchor::BottomRight: top = y - total_h; break;
    default: break;
  }
  const cv::Point origin(static_cast<int>(std::lround(left)), static_cast<int>(std::lround(top)) + e.height);
  cv::Mat m = wrap(image);
  cv::putText(m, text, origin, cvFont(style.font), style.scale, scalar(style.color), style.thickness, cv::LINE_AA);
  return {origin.x, origin.y - e.height};
}

void drawTextVertical(Image& image, const std::string& text, double x, double y, const TextStyle& style) {
  const TextExtent e = measureText(text, style);
  const int pad = 2;
  // Draw into a coverage mask, turn it, and blend the text colour through it, so the text
  // sits on whatever background is there.
  cv::Mat mask = cv::Mat::zeros(e.height + e.descent + 2 * pad, e.width + 2 * pad, CV_8UC1);
  cv::putText(mask, text, cv::Point(pad, pad + e.height), cvFont(style.font), style.scale, cv::Scalar(255),
              style.thickness, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(mask, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = static_cast<int>(std::lround(x - turned.cols / 2.0));
  const int y0 = static_cast<int>(std::lround(y - turned.rows / 2.0));
  for (int r = 0; r < turned.rows; ++r) {
    const int iy = y0 + r;
    if (iy < 0 || iy >= image.height) continue;
    for (int c = 0; c < turned.cols; ++c) {
      const int ix = x0 + c;
      if (ix < 0 || ix >= image.width) continue;
      const double a = turned.at<uint8_t>(r, c) / 255.0;
      if (a <= 0) continue;
      image.set(ix, iy, image.at(ix, iy).mix(style.color, a));
    }
  }
}

void drawLine(Image& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, Color color, int width,
              LineStyle style) {
  drawPolyline(image, {a, b}, color, width, style);
}

void drawPolyline(Image& image, const std::vector<Eigen::Vector2d>& points, Color color, int width,
                  LineStyle style) {
  if (points.size() < 2) return;
  cv::Mat m = wrap(image);
  auto stroke = [&](const std::vector<Eigen::Vector2d>& piece) {
    std::vector<cv::Point> pts;
    pts.reserve(piece.size());
    for (const auto& p : piece) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      pts.push_back(fixed(p));
    }
    if (pts.size() >= 2) cv::polylines(m, pts, false, scalar(color), width, cv::LINE_AA, kShift);
  };
  if (style == LineStyle::Solid) {
    stroke(points);
    return;
  }
  const double on = style == LineStyle::Dashed ? 7.0 + 2 * width : 1.5 * width + 0.5;
  const double off = style == LineStyle::Dashed ? 4.0 + width : 2.5 * width + 1.5;
  for (const auto& piece : dashPieces(points, on, off)) stroke(piece);
}

void fillRect(Image& image, double x0, double y0, double x1, double y1, Color color, double alpha) {
  const cv::Rect r = clippedRect(image, x0, y0, x1 - 1, y1 - 1);
  if (r.empty()) return;
  cv::Mat roi = wrap(image)(r);
  if (alpha >= 1.0) {
    roi.setTo(scalar(color));
    return;
  }
  cv::Mat solid(roi.size(), roi.type(), scalar(color));
  cv::addWeighted(solid, alpha, roi, 1.0 - alpha, 0.0, roi);
}

void drawRect(Image& image, double x0, double y0, double x1, double y1, Color color, int width) {
  cv::Mat m = wrap(image);
  cv::rectangle(m, cv::Point(static_cast<int>(std::lround(x0)), static_cast<int>(std::lround(y0))),
                cv::Point(static_cast<int>(std::lround(x1)), static_cast<int>(std::lround(y1))), scalar(color), width,
                cv::LINE_8);
}

void fillCircle(Image& image, const Eigen::Vector2d& center, double radius, Color color, double alpha) {
  const cv::Rect r = clippedRect(image, center.x() - radius - 2, center.y() - radius - 2, center.x() + radius + 2,
                                 center.y() + radius + 2);
  if (r.empty()) return;
  cv::Mat roi = wrap(image)(r);
  const Eigen::Vector2d local = center - Eigen::Vector2d(r.x, r.y);
  const int fixed_radius = static_cast<int>(std::lround(radius * kOne));
  if (alpha >= 1.0) {
    cv::circle(roi, fixed(local), fixed_radius, scalar(color), cv::FILLED, cv::LINE_AA, kShift);
    return;
  }
  cv::Mat layer = roi.clone();
  cv::circle(layer, fixed(local), fixed_radius, scalar(color), cv::FILLED, cv::LINE_AA, kShift);
  cv::addWeighted(layer, alpha, roi, 1.0 - alpha, 0.0, roi);
}

void drawCircle(Image& image, const Eigen::Vector2d& center, double radius, Color color, int width) {
  cv::Mat m = wrap(image);
  cv::circle(m, fixed(center), static_cast<int>(std::lround(radius * kOne)), scalar(color), width, cv::LINE_AA,
             kShift);
}

void drawMarker(Image& image, const Eigen::Vector2d& c, Marker marker, double size, Color color) {
  const double h = size / 2.0;
  const Color edge = color.scaled(0.55);
  cv::Mat m = wrap(image);
  auto polygon = [&](const std::vector<Eigen::Vector2d>& corners) {
    std::vector<cv::Point> pts;
    for (const auto& p : corners) pts.push_back(fixed(c + p));
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{pts}, scalar(color), cv::LINE_AA, kShift);
    cv::polylines(m, pts, true, scalar(edge), 1, cv::LINE_AA, kShift);
  };
  switch (marker) {
    case Marker::Circle:
      fillCircle(image, c, h, color);
      drawCircle(image, c, h, edge, 1);
      break;
    case Marker::Square: polygon({{-h, -h}, {h, -h}, {h, h}, {-h, h}}); break;
    case Marker::Diamond: polygon({{0, -h * 1.25}, {h * 1.25, 0}, {0, h * 1.25}, {-h * 1.25, 0}}); break;
    case Marker::TriangleUp: polygon({{0, -h * 1.2}, {h * 1.1, h * 0.8}, {-h * 1.1, h * 0.8}}); break;
    case Marker::Star: {
      std::vector<Eigen::Vector2d> corners;
      for (int k = 0; k < 10; ++k) {
        const double angle = -M_PI / 2 + k * M_PI / 5;
        const double radius = (k % 2 == 0 ? 1.35 : 0.55) * h;
        corners.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
      }
      polygon(corners);
      break;
    }
    case Marker::Cross:
      drawLine(image, c + Eigen::Vector2d(-h, -h), c + Eigen::Vector2d(h, h), color, 2);
      drawLine(image, c + Eigen::Vector2d(-h, h), c + Eigen::Vector2d(h, -h), color, 2);
      break;
    case Marker::Plus:
      drawLine(image, c + Eigen::Vector2d(-h, 0), c + Eigen::Vector2d(h, 0), color, 2);
      drawLine(image, c + Eigen::Vector2d(0, -h), c + Eigen::Vector2d(0, h), color, 2);
      break;
  }
}

void paste(Image& dst, const Image& src, int x, int y) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(dst.width, x + src.width), y1 = std::min(dst.height, y + src.height);
  for (int yy = y0; yy < y1; ++yy)
    std::copy_n(src.row(yy - y) + (x0 - x) * 3, (x1 - x0) * 3, dst.row(yy) + x0 * 3);
}

Image downsample(const Image& src, int factor) {
  if (factor <= 1) return src;
  Image out(src.width / factor, src.height / factor, Color{});
  cv::Mat dst = wrap(out);
  cv::resize(wrap(src)(cv::Rect(0, 0, out.width * factor, out.height * factor)), dst, dst.size(), 0, 0,
             cv::INTER_AREA);
  return out;
}

std::string encodePng(const Image& image) {
  std::vector<uchar> buffer;
  if (!cv::imencode(".png", wrap(image), buffer, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    throw Error(ErrorKind::Internal, "PNG encoding failed");
  return std::string(buffer.begin(), buffer.end());
}

Image decodePng(const std::string& bytes) {
  const std::vector<uchar> buffer(bytes.begin(), bytes.end());
  cv::Mat m = cv::imdecode(buffer, cv::IMREAD_COLOR);
  if (m.empty()) throw Error(ErrorKind::Io, "not a decodable image");
  Image out(m.cols, m.rows, Color{});
  for (int y = 0; y < m.rows; ++y) std::copy_n(m.ptr<uint8_t>(y), m.cols * 3, out.row(y));
  return out;
}

void writePng(const std::filesystem::path& path, const Image& image) { writeFileAtomically(path, encodePng(image)); }

}  // namespace sg::report

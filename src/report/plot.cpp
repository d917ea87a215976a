#include "sphereguard/report/plot.h"

#include <algorithm>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "sphereguard/report/style.h"

namespace sg::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// Where a data range lands on the axis: padded so that a flat series is not glued to a
// border, with a fallback for no data at all.
std::pair<double, double> paddedRange(Range r, bool include_zero) {
  if (!r.valid()) return {0.0, 1.0};
  if (include_zero) {
    r.lo = std::min(r.lo, 0.0);
    r.hi = std::max(r.hi, 0.0);
  }
  if (r.hi - r.lo < 1e-12) {
    const double pad = std::max(std::abs(r.lo) * 0.1, 1e-3);
    return {r.lo - pad, r.hi + pad};
  }
  return {r.lo, r.hi};
}

struct LegendEntry {
  std::string name;
  Color color;
  int width = 2;
  LineStyle style = LineStyle::Solid;
  std::optional<Marker> marker;
  Color marker_color;
};

constexpr int kSwatch = 22;
// Legend text: tick-sized, in ink (four entries fit one row of a 460 px panel).
constexpr TextStyle kLegendText{0.45, style::kInk, Font::Regular, 1};

int legendEntryWidth(const LegendEntry& e) { return kSwatch + 5 + measureText(e.name, kLegendText).width + 14; }

// Lays the legend out in rows across `width`; returns the rows' height.
int legendHeight(const std::vector<LegendEntry>& entries, int width) {
  if (entries.empty()) return 0;
  int rows = 1, x = 0;
  for (const auto& e : entries) {
    const int w = legendEntryWidth(e);
    if (x > 0 && x + w > width) {
      ++rows;
      x = 0;
    }
    x += w;
  }
  return rows * 20;
}

void drawLegend(Image& image, const std::vector<LegendEntry>& entries, int left, int top, int width) {
  int x = left, y = top + 10;
  for (const auto& e : entries) {
    const int w = legendEntryWidth(e);
    if (x > left && x + w > left + width) {
      x = left;
      y += 20;
    }
    if (e.marker) {
      drawMarker(image, {x + kSwatch / 2.0, y}, *e.marker, 10, e.marker_color);
    } else {
      drawLine(image, {x + 1.0, y + 0.5}, {x + kSwatch - 1.0, y + 0.5}, e.color, e.width, e.style);
    }
    drawText(image, e.name, x + kSwatch + 5, y, Anchor::Left, kLegendText);
    x += w;
  }
}

}  // namespace

double niceNumber(double x, bool round) {
  if (!(x > 0) || !std::isfinite(x)) return 1.0;
  const double exponent = std::floor(std::log10(x));
  const double decade = std::pow(10.0, exponent);
  const double f = x / decade;
  double nice;
  if (round)
    nice = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  else
    nice = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  return nice * decade;
}

Ticks niceTicks(double data_lo, double data_hi, int target_count) {
  Ticks t;
  if (!std::isfinite(data_lo) || !std::isfinite(data_hi)) return niceTicks(0, 1, target_count);
  if (data_hi < data_lo) std::swap(data_lo, data_hi);
  if (data_hi - data_lo < 1e-12) {
    const double pad = std::max(std::abs(data_lo) * 0.1, 1e-3);
    data_lo -= pad;
    data_hi += pad;
  }
  const int n = std::max(2, target_count);
  // The step is the rounded nice number of span/(n−1) (Heckbert first rounds the span up
  // to a nice number as well, which can leave a whole empty tick interval at the end).
  t.step = niceNumber((data_hi - data_lo) / (n - 1), true);
  // The tolerance keeps a data bound that sits on a tick (to rounding) from adding a tick.
  t.lo = std::floor(data_lo / t.step + 1e-9) * t.step;
  t.hi = std::ceil(data_hi / t.step - 1e-9) * t.step;
  const int count = static_cast<int>(std::lround((t.hi - t.lo) / t.step));
  for (int i = 0; i <= count; ++i) {
    double v = t.lo + i * t.step;
    if (std::abs(v) < t.step * 1e-9) v = 0.0;  // no "-0.0"
    t.values.push_back(v);
  }
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(t.step) + 1e-9)));
  return t;
}

std::string formatNumber(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, decimals), value);
  std::string s = buffer;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    bool all_zero = std::all_of(s.begin() + 1, s.end(), [](char c) { return c == '0' || c == '.'; });
    if (all_zero) s.erase(0, 1);
  }
  return s;
}

namespace {

// Legend entries: every named series, then each distinct marker legend. A legend text shared
// by markers of several colours (start of each arm) shows its shape in neutral ink.
std::vector<LegendEntry> linePlotLegend(const LinePlot& plot) {
  std::vector<LegendEntry> legend;
  for (const auto& s : plot.series)
    if (!s.name.empty()) legend.push_back({s.name, s.color, s.width, s.style, std::nullopt, {}});
  for (const auto& p : plot.points) {
    if (p.legend.empty()) continue;
    auto it = std::find_if(legend.begin(), legend.end(), [&](const LegendEntry& e) { return e.marker && e.name == p.legend; });
    if (it == legend.end())
      legend.push_back({p.legend, p.color, 1, LineStyle::Solid, p.shape, p.color});
    else if (!(it->marker_color == p.color))
      it->marker_color = style::kMutedInk;
  }
  return legend;
}

// Where a line plot's parts go: the plot area (left, top, its size), the data range it
// shows, and the ticks.
struct LinePlotLayout {
  int title_h = 0, pad_right = 18;
  int left = 0, top = 0, area_w = 0, area_h = 0;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  Ticks xt, yt;
  double px(double x) const { return (x - x_lo) / (x_hi - x_lo) * area_w; }
  double py(double y) const { return area_h - (y - y_lo) / (y_hi - y_lo) * area_h; }
};

LinePlotLayout layOutLinePlot(const LinePlot& plot, const std::vector<LegendEntry>& legend, int width, int height) {
  Range xr, yr;
  for (const auto& s : plot.series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i]) || !std::isfinite(s.x[i])) continue;
      xr.add(s.x[i]);
      yr.add(s.y[i]);
    }
  }
  for (const auto& p : plot.points) {
    xr.add(p.x);
    yr.add(p.y);
  }
  for (const auto& t : plot.thresholds) yr.add(t.y);
  LinePlotLayout l;
  std::tie(l.x_lo, l.x_hi) = plot.x_range ? *plot.x_range : paddedRange(xr, false);
  std::tie(l.y_lo, l.y_hi) = plot.y_range ? *plot.y_range : paddedRange(yr, plot.y_include_zero);

  l.title_h = plot.title.empty() ? 8 : 34;
  // The legend's width depends on the left margin and the margin on the tick labels, which
  // depend on the area's height: estimate the margin, then settle the ticks.
  const int legend_h = legendHeight(legend, width - 90 - l.pad_right);
  l.top = l.title_h + legend_h + (legend_h > 0 ? 8 : 4);
  const int bottom = height - (plot.x_label.empty() ? 28 : 50);
  l.area_h = std::max(10, bottom - l.top);
  l.yt = niceTicks(l.y_lo, l.y_hi, std::max(3, l.area_h / 45));
  if (!plot.y_range && !plot.equal_aspect) {
    l.y_lo = l.yt.lo;
    l.y_hi = l.yt.hi;
  }
  int tick_w = 0;
  for (double v : l.yt.values) tick_w = std::max(tick_w, measureText(formatNumber(v, l.yt.decimals), style::kTick).width);
  l.left = 14 + (plot.y_label.empty() ? 0 : 22) + tick_w + 8;
  const int right = width - l.pad_right;
  l.area_w = std::max(10, right - l.left);

  if (plot.equal_aspect) {
    // Widen the tighter axis about its centre until both have the same metres per pixel.
    const double sx = (l.x_hi - l.x_lo) / l.area_w, sy = (l.y_hi - l.y_lo) / l.area_h;
    const double s = std::max(sx, sy) * 1.08;
    const double cx = (l.x_lo + l.x_hi) / 2, cy = (l.y_lo + l.y_hi) / 2;
    l.x_lo = cx - s * l.area_w / 2;
    l.x_hi = cx + s * l.area_w / 2;
    l.y_lo = cy - s * l.area_h / 2;
    l.y_hi = cy + s * l.area_h / 2;
    l.yt = niceTicks(l.y_lo, l.y_hi, std::max(3, l.area_h / 45));
  }
  l.xt = niceTicks(l.x_lo, l.x_hi, std::max(3, l.area_w / 75));
  if (!plot.x_range && !plot.equal_aspect) {
    l.x_lo = l.xt.lo;
    l.x_hi = l.xt.hi;
  }
  return l;
}

// The plot area on its own image, so that lines leaving the range are clipped by it: bands,
// grid, thresholds, series, markers with their labels, threshold labels.
Image drawLinePlotArea(const LinePlot& plot, const LinePlotLayout& l) {
  const int area_w = l.area_w, area_h = l.area_h;
  auto px = [&](double x) { return l.px(x); };
  auto py = [&](double y) { return l.py(y); };
  Image area(area_w, area_h, style::kPanel);
  for (const auto& b : plot.bands) {
    const double a = py(std::max(b.y0, b.y1)), c = py(std::min(b.y0, b.y1));
    fillRect(area, 0, std::max(0.0, a), area_w, std::min<double>(area_h, c), b.color, b.alpha);
    if (!b.label.empty() && c - a > 16) {
      TextStyle s = style::kTick;
      s.color = b.color.scaled(0.8);
      drawText(area, b.label, 6, std::clamp((a + c) / 2, 8.0, area_h - 8.0), Anchor::Left, s);
    }
  }
  for (double v : l.xt.values)
    if (v >= l.x_lo - 1e-12 && v <= l.x_hi + 1e-12) drawLine(area, {px(v), 0}, {px(v), double(area_h)}, style::kGrid, 1);
  for (double v : l.yt.values)
    if (v >= l.y_lo - 1e-12 && v <= l.y_hi + 1e-12) drawLine(area, {0, py(v)}, {double(area_w), py(v)}, style::kGrid, 1);
  for (const auto& t : plot.thresholds) drawLine(area, {0, py(t.y)}, {double(area_w), py(t.y)}, t.color, 1, t.style);

  for (const auto& s : plot.series) {
    std::vector<Eigen::Vector2d> run;
    auto flush = [&] {
      if (run.size() == 1) fillCircle(area, run[0], s.width, s.color);
      drawPolyline(area, run, s.color, s.width, s.style);
      run.clear();
    };
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      run.emplace_back(px(s.x[i]), py(s.y[i]));
    }
    flush();
  }
  for (const auto& p : plot.points) {
    const Eigen::Vector2d c(px(p.x), py(p.y));
    drawMarker(area, c, p.shape, p.size, p.color);
    if (!p.label.empty()) {
      // Below the marker (paths come in from above as often as from below, but the legend
      // and title sit above), on a backing so that lines under it stay readable.
      const TextExtent e = measureText(p.label, style::kTick);
      const bool right_side = c.x() < area_w * 0.7;
      const double x = right_side ? c.x() + p.size * 0.4 : c.x() - p.size * 0.4 - e.width;
      const double y = c.y() + p.size * 0.9 + e.height + e.descent < area_h ? c.y() + p.size * 0.9
                                                                            : c.y() - p.size * 0.9 - e.height - e.descent;
      fillRect(area, x - 2, y - 1, x + e.width + 2, y + e.height + e.descent + 1, style::kPanel, 0.85);
      drawText(area, p.label, x, y, Anchor::TopLeft, style::kTick);
    }
  }
  for (const auto& t : plot.thresholds) {
    if (t.label.empty()) continue;
    TextStyle s = style::kTick;
    s.color = t.color.scaled(0.85);
    const double y = py(t.y);
    // Above the line unless that leaves the area, on a backing so that series stay readable.
    const bool above = y > 16;
    const TextExtent e = measureText(t.label, s);
    const double ty = above ? y - 3 - e.height - e.descent : y + 3;
    fillRect(area, area_w - 9 - e.width, ty - 1, area_w - 3, ty + e.height + e.descent + 1, style::kPanel, 0.85);
    drawText(area, t.label, area_w - 6, ty, Anchor::TopRight, s);
  }
  return area;
}

// Ticks and their labels, the axis labels and the title around the area.
void drawLinePlotAxes(Image& image, const LinePlot& plot, const LinePlotLayout& l, int height) {
  for (double v : l.xt.values) {
    if (v < l.x_lo - 1e-12 || v > l.x_hi + 1e-12) continue;
    const double x = l.left + l.px(v);
    drawLine(image, {x, double(l.top + l.area_h)}, {x, double(l.top + l.area_h + 5)}, style::kAxis, 1);
    drawText(image, formatNumber(v, l.xt.decimals), x, l.top + l.area_h + 8, Anchor::Top, style::kTick);
  }
  for (double v : l.yt.values) {
    if (v < l.y_lo - 1e-12 || v > l.y_hi + 1e-12) continue;
    const double y = l.top + l.py(v);
    drawLine(image, {double(l.left - 5), y}, {double(l.left - 1), y}, style::kAxis, 1);
    drawText(image, formatNumber(v, l.yt.decimals), l.left - 8, y, Anchor::Right, style::kTick);
  }
  if (!plot.x_label.empty()) drawText(image, plot.x_label, l.left + l.area_w / 2.0, height - 8, Anchor::Bottom, style::kLabel);
  if (!plot.y_label.empty()) drawTextVertical(image, plot.y_label, 16, l.top + l.area_h / 2.0, style::kLabel);
  if (!plot.title.empty()) drawText(image, plot.title, l.left, 9, Anchor::TopLeft, style::kSubtitle);
}

}  // namespace

Image renderLinePlot(const LinePlot& plot, int width, int height) {
  Image image(width, height, style::kBackground);
  const std::vector<LegendEntry> legend = linePlotLegend(plot);
  const LinePlotLayout layout = layOutLinePlot(plot, legend, width, height);
  paste(image, drawLinePlotArea(plot, layout), layout.left, layout.top);
  drawRect(image, layout.left - 1, layout.top - 1, layout.left + layout.area_w, layout.top + layout.area_h,
           style::kPanelBorder, 1);
  drawLinePlotAxes(image, plot, layout, height);
  drawLegend(image, legend, layout.left, layout.title_h, width - layout.left - layout.pad_right);
  return image;
}

Image renderBarChart(const BarChart& chart, int width) {
  const int bar_h = 13, bar_gap = 2, group_gap = 12;
  const int series_n = std::max<int>(1, static_cast<int>(chart.series.size()));
  const int group_h = series_n * bar_h + (series_n - 1) * bar_gap;
  const int categories = static_cast<int>(chart.categories.size());

  std::vector<LegendEntry> legend;
  for (const auto& s : chart.series) legend.push_back({s.name, s.color, 1, LineStyle::Solid, Marker::Square, s.color});

  int label_w = 0;
  for (const auto& c : chart.categories) label_w = std::max(label_w, measureText(c, style::kLabel).width);
  const int left = 16 + label_w + 10;
  const int right = width - 60;  // room for the value written after the longest bar
  const int area_w = std::max(20, right - left);
  const int title_h = chart.title.empty() ? 8 : 34;
  const int legend_h = legendHeight(legend, area_w);
  const int top = title_h + legend_h + 8;
  const int area_h = std::max(1, categories) * (group_h + group_gap) + group_gap;
  const int height = top + area_h + 56;

  Image image(width, height, style::kBackground);
  Range vr;
  vr.add(0.0);
  for (const auto& s : chart.series)
    for (double v : s.values) vr.add(v);
  const Ticks ticks = niceTicks(std::min(0.0, vr.lo), vr.hi, std::max(3, area_w / 90));
  auto px = [&](double v) { return (v - ticks.lo) / (ticks.hi - ticks.lo) * area_w; };

  Image area(area_w, area_h, style::kPanel);
  for (double v : ticks.values) drawLine(area, {px(v), 0}, {px(v), double(area_h)}, style::kGrid, 1);
  for (int c = 0; c < categories; ++c) {
    const int group_top = group_gap + c * (group_h + group_gap);
    for (int s = 0; s < static_cast<int>(chart.series.size()); ++s) {
      const auto& series = chart.series[s];
      const double v = c < static_cast<int>(series.values.size()) ? series.values[c] : kNaN;
      const int y0 = group_top + s * (bar_h + bar_gap);
      TextStyle value_style = style::kTick;
      if (!std::isfinite(v)) {
        drawText(area, "n/a", px(0) + 4, y0 + bar_h / 2.0, Anchor::Left, value_style);
        continue;
      }
      const double x0 = px(std::min(0.0, v)), x1 = px(std::max(0.0, v));
      fillRect(area, x0, y0, std::max(x1, x0 + 1), y0 + bar_h, series.color);
      const std::string text = formatNumber(v, chart.value_decimals);
      const int tw = measureText(text, value_style).width;
      if (x1 + 4 + tw < area_w) {
        drawText(area, text, x1 + 4, y0 + bar_h / 2.0, Anchor::Left, value_style);
      } else {
        value_style.color = style::kBackground;
        drawText(area, text, x1 - 4, y0 + bar_h / 2.0, Anchor::Right, value_style);
      }
    }
  }
  drawLine(area, {px(0), 0}, {px(0), double(area_h)}, style::kAxis, 1);
  paste(image, area, left, top);
  drawRect(image, left - 1, top - 1, left + area_w, top + area_h, style::kPanelBorder, 1);

  for (int c = 0; c < categories; ++c) {
    const double y = top + group_gap + c * (group_h + group_gap) + group_h / 2.0;
    drawText(image, chart.categories[c], left - 10, y, Anchor::Right, style::kLabel);
  }
  for (double v : ticks.values) {
    const double x = left + px(v);
    drawLine(image, {x, double(top + area_h)}, {x, double(top + area_h + 5)}, style::kAxis, 1);
    drawText(image, formatNumber(v, ticks.decimals), x, top + area_h + 8, Anchor::Top, style::kTick);
  }
  if (!chart.value_label.empty())
    drawText(image, chart.value_label, left + area_w / 2.0, height - 8, Anchor::Bottom, style::kLabel);
  if (!chart.title.empty()) drawText(image, chart.title, 16, 9, Anchor::TopLeft, style::kSubtitle);
  drawLegend(image, legend, left, title_h, area_w);
  return image;
}

}  // namespace sg::report

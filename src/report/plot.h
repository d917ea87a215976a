#pragma once
// Charts for the report, kept in one place: line plots with several series (time series,
// paths in a plane), threshold lines, shaded bands and point markers; and grouped
// horizontal bar charts (one group per link, one bar per compared sphere set).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sphereguard/report/canvas.h"

namespace sg::report {

// Axis ticks at "nice" numbers: the step is span/(target_count − 1) rounded to 1, 2 or 5 ×
// 10^k (after Heckbert, Graphics Gems 1990); `lo`/`hi` are the first and last tick, the
// multiples of the step just enclosing the data range.
struct Ticks {
  double lo = 0, hi = 1, step = 0.2;
  std::vector<double> values;
  int decimals = 1;  // digits after the point that tell the ticks apart
};
Ticks niceTicks(double data_lo, double data_hi, int target_count = 6);
// The nice number near `x`: rounded (for steps) or the next one up (for ranges).
double niceNumber(double x, bool round);
std::string formatNumber(double value, int decimals);

struct Series {
  std::string name;  // legend entry ("" = not in the legend)
  std::vector<double> x, y;  // NaN in y breaks the line
  Color color{31, 119, 180};
  int width = 2;
  LineStyle style = LineStyle::Solid;
};

struct ThresholdLine {
  double y = 0;
  std::string label;  // drawn at the line's right end
  Color color{120, 120, 120};
  LineStyle style = LineStyle::Dashed;
};

struct Band {  // a horizontal stripe of the plot area, e.g. the collision zone
  double y0 = 0, y1 = 0;
  Color color{214, 39, 40};
  double alpha = 0.08;
  std::string label;  // drawn inside the band, left
};

struct PointMarker {
  double x = 0, y = 0;
  Marker shape = Marker::Circle;
  Color color{33, 37, 41};
  double size = 11;
  std::string legend;  // legend entry ("" = none; one entry per distinct text)
  std::string label;   // text beside the marker ("" = none)
};

struct LinePlot {
  std::string title;
  std::string x_label;  // with unit: "time [s]"
  std::string y_label;
  std::vector<Series> series;
  std::vector<ThresholdLine> thresholds;
  std::vector<Band> bands;
  std::vector<PointMarker> points;
  std::optional<std::pair<double, double>> x_range;  // fixed range, else from the data
  std::optional<std::pair<double, double>> y_range;
  bool equal_aspect = false;   // one data unit is as long on both axes (paths in a plane)
  bool y_include_zero = false;
};

Image renderLinePlot(const LinePlot& plot, int width, int height);

struct BarSeries {
  std::string name;
  std::vector<double> values;  // one per category; NaN = not available
  Color color{31, 119, 180};
};

struct BarChart {
  std::string title;
  std::string value_label;  // "excess ratio (union outside mesh / mesh volume)"
  std::vector<std::string> categories;  // one group each (links), top to bottom
  std::vector<BarSeries> series;        // one bar per group each
  int value_decimals = 2;
};

// Horizontal bars (long link names stay readable); height grows with the category count.
Image renderBarChart(const BarChart& chart, int width);

}  // namespace sg::report

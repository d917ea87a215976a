// Axis ticks at nice numbers, checked against ticks worked out by hand, and the charts'
// basic promises (size, something drawn, clipping to the plot area).
#include <gtest/gtest.h>

#include <cmath>

#include "sphereguard/report/plot.h"

namespace sg::report {
namespace {

void expectTicks(const Ticks& t, const std::vector<double>& expected, double step) {
  ASSERT_EQ(t.values.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(t.values[i], expected[i], 1e-12) << i;
  EXPECT_NEAR(t.step, step, 1e-15);
}

TEST(NiceNumber, RoundsToOneTwoFive) {
  EXPECT_DOUBLE_EQ(niceNumber(0.23, true), 0.2);
  EXPECT_DOUBLE_EQ(niceNumber(0.34, true), 0.5);
  EXPECT_DOUBLE_EQ(niceNumber(7.2, true), 10.0);
  EXPECT_DOUBLE_EQ(niceNumber(1.4, true), 1.0);
  EXPECT_DOUBLE_EQ(niceNumber(1.2, false), 2.0);  // ceiling variant
  EXPECT_DOUBLE_EQ(niceNumber(3000, false), 5000.0);
}

TEST(NiceTicks, UnitInterval) {
  // span 1, 6 ticks → step nice(1/5 = 0.2) = 0.2.
  expectTicks(niceTicks(0.0, 1.0, 6), {0, 0.2, 0.4, 0.6, 0.8, 1.0}, 0.2);
}

TEST(NiceTicks, UnroundBounds) {
  // span 9.57, 5 ticks → 9.57/4 = 2.39 → step 2; floor(0.13/2)·2 = 0, ceil(9.7/2)·2 = 10.
  expectTicks(niceTicks(0.13, 9.7, 5), {0, 2, 4, 6, 8, 10}, 2.0);
}

TEST(NiceTicks, NegativeRange) {
  // span 2.4, 6 ticks → 0.48 → step 0.5; −1.7 → −2.0, 0.7 → 1.0.
  const Ticks t = niceTicks(-1.7, 0.7, 6);
  expectTicks(t, {-2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0}, 0.5);
  EXPECT_EQ(t.decimals, 1);
  EXPECT_EQ(formatNumber(t.values[4], t.decimals), "0.0");  // not "-0.0"
}

TEST(NiceTicks, SmallValuesKeepTheirDigits) {
  // span 0.0042, 5 ticks → 0.00105 → step 0.001; 0.0012 → 0.001, 0.0054 → 0.006.
  const Ticks t = niceTicks(0.0012, 0.0054, 5);
  expectTicks(t, {0.001, 0.002, 0.003, 0.004, 0.005, 0.006}, 0.001);
  EXPECT_EQ(t.decimals, 3);
  EXPECT_EQ(formatNumber(t.values[1], t.decimals), "0.002");
}

TEST(NiceTicks, BoundOnATickAddsNoTick) {
  // 0..20 with 5 ticks: step nice(5) = 5 → exactly 0, 5, 10, 15, 20.
  expectTicks(niceTicks(0.0, 20.0, 5), {0, 5, 10, 15, 20}, 5.0);
}

TEST(NiceTicks, FlatDataStillGetsARange) {
  const Ticks t = niceTicks(2.0, 2.0, 5);
  ASSERT_GE(t.values.size(), 2u);
  EXPECT_LE(t.lo, 2.0);
  EXPECT_GE(t.hi, 2.0);
  EXPECT_LT(t.lo, t.hi);
}

TEST(LinePlot, HasTheRequestedSizeAndDrawsTheSeries) {
  LinePlot plot;
  plot.title = "test";
  plot.x_label = "time [s]";
  plot.y_label = "value [m]";
  Series s{"a", {0, 1, 2, 3}, {0, 1, 0, 1}, Color{255, 0, 0}};
  plot.series.push_back(s);
  plot.thresholds.push_back({0.5, "half"});
  const Image image = renderLinePlot(plot, 500, 300);
  EXPECT_EQ(image.width, 500);
  EXPECT_EQ(image.height, 300);
  int red = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Color c = image.at(x, y);
      if (c.r > 200 && c.g < 80 && c.b < 80) ++red;
    }
  EXPECT_GT(red, 300);  // three segments of ~100+ px, 2 px wide (plus the legend swatch)
}

TEST(LinePlot, ClipsToTheFixedRange) {
  LinePlot plot;
  plot.series.push_back({"", {0, 1}, {100, 100}, Color{255, 0, 0}});  // far above the range
  plot.series.push_back({"", {0, 1}, {0.5, 0.5}, Color{0, 0, 255}});
  plot.y_range = std::make_pair(0.0, 1.0);
  plot.x_range = std::make_pair(0.0, 1.0);
  const Image image = renderLinePlot(plot, 300, 200);
  int red = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Color c = image.at(x, y);
      if (c.r > 200 && c.g < 80 && c.b < 80) ++red;
    }
  EXPECT_EQ(red, 0);
}

TEST(BarChart, GrowsWithTheCategories) {
  BarChart chart;
  chart.series.push_back({"ours", {0.1, 0.2}, Color{0, 0, 255}});
  chart.categories = {"a", "b"};
  const int h2 = renderBarChart(chart, 600).height;
  chart.categories = {"a", "b", "c", "d"};
  chart.series[0].values = {0.1, 0.2, NAN, 0.4};
  const int h4 = renderBarChart(chart, 600).height;
  EXPECT_GT(h4, h2);
}

}  // namespace
}  // namespace sg::report

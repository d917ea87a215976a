#include "sphereguard/report/sim_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "sphereguard/report/arm_spheres.h"
#include "sphereguard/report/format.h"
#include "sphereguard/report/style.h"

namespace sg::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kTitleBar = 50;
constexpr int kColumnHeader = 30;

double finiteOrNaN(double v) { return std::isfinite(v) ? v : kNaN; }

std::vector<double> times(const sim::Trace& trace) {
  std::vector<double> t;
  t.reserve(trace.samples.size());
  for (const auto& s : trace.samples) t.push_back(s.t);
  return t;
}

std::string armName(const sim::Trace& trace, int arm) {
  const std::string& name = trace.arm_names[arm];
  return name.empty() ? (arm == 0 ? "left" : "right") : name;
}

Color armColor(int arm) { return arm == 0 ? style::kLeftArm : style::kRightArm; }

// The arms a figure draws: a one-arm robot's placeholder (config::kPlaceholderArmName) has
// no path, speed or tool to show.
int armsShown(const sim::Trace& trace) { return trace.arm_names[1] == config::kPlaceholderArmName ? 1 : 2; }

// Smallest and largest finite value a plot shows (series and threshold lines).
std::pair<double, double> dataRange(const LinePlot& plot, bool y_axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : plot.series)
    for (double v : y_axis ? s.y : s.x)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  for (const auto& p : plot.points) {
    const double v = y_axis ? p.y : p.x;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

// Gives every plot of a row the same axes (the union of their data, on nice ticks).
void shareRange(std::vector<LinePlot>& plots, bool y_axis, bool include_zero, double clip_hi) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : plots) {
    const auto [a, b] = dataRange(p, y_axis);
    lo = std::min(lo, a);
    hi = std::max(hi, b);
    if (y_axis)
      for (const auto& t : p.thresholds) {
        lo = std::min(lo, t.y);
        hi = std::max(hi, t.y);
      }
  }
  if (!(lo <= hi)) return;
  if (include_zero) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  hi = std::min(hi, clip_hi);
  const Ticks ticks = niceTicks(lo, hi, 6);
  for (auto& p : plots) (y_axis ? p.y_range : p.x_range) = std::make_pair(ticks.lo, ticks.hi);
}

Image gridImage(const std::vector<std::vector<Image>>& rows, const std::vector<const sim::Trace*>& runs,
                const std::string& title) {
  if (rows.empty() || rows.front().empty()) return Image(400, 100, style::kBackground);
  const int panel_w = rows.front().front().width;
  int height = kTitleBar + kColumnHeader;
  for (const auto& row : rows) height += row.front().height;
  const int width = static_cast<int>(runs.size()) * panel_w;
  Image image(width, height, style::kBackground);
  drawText(image, title, 18, 14, Anchor::TopLeft, style::kTitle);
  drawLine(image, {18.0, kTitleBar - 6.0}, {width - 18.0, kTitleBar - 6.0}, style::kPanelBorder, 1);
  for (size_t c = 0; c < runs.size(); ++c) {
    TextStyle head = style::kSubtitle;
    head.color = style::controllerColor(runs[c]->controller);
    drawText(image, "controller: " + runs[c]->controller, c * panel_w + panel_w / 2.0, kTitleBar + kColumnHeader / 2.0,
             Anchor::Center, head);
  }
  int y = kTitleBar + kColumnHeader;
  for (const auto& row : rows) {
    for (size_t c = 0; c < row.size(); ++c) paste(image, row[c], static_cast<int>(c) * panel_w, y);
    y += row.front().height;
  }
  return image;
}

}  // namespace

int closestApproachTick(const sim::Trace& trace) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  bool any_truth = false;
  for (const auto& s : trace.samples) any_truth = any_truth || std::isfinite(s.true_distance);
  for (size_t i = 0; i < trace.samples.size(); ++i) {
    const double d = any_truth ? trace.samples[i].true_distance : trace.samples[i].sphere_gap;
    if (best < 0 || d < best_d) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

LinePlot betaPlot(const sim::Trace& trace, double beta_guard) {
  LinePlot plot;
  plot.title = "beta_min (sensitivity index)";
  plot.x_label = "time [s]";
  plot.y_label = "beta_min [-]";
  Series s{"", times(trace), {}, style::controllerColor(trace.controller), 2, LineStyle::Solid};
  for (const auto& sample : trace.samples) s.y.push_back(finiteOrNaN(sample.beta_min));
  plot.series.push_back(std::move(s));
  plot.thresholds.push_back({1.0, "beta = 1: repulsion starts", style::kThreshold, LineStyle::Dashed});
  plot.thresholds.push_back({beta_guard, "beta_guard = " + formatFixed(beta_guard, 2), style::kOther, LineStyle::Dashed});
  plot.bands.push_back({-1e6, 0.0, style::kProblem, 0.09, "spheres touch"});
  return plot;
}

LinePlot speedPlot(const sim::Trace& trace) {
  LinePlot plot;
  plot.title = "end-effector speed";
  plot.x_label = "time [s]";
  plot.y_label = "speed [m/s]";
  plot.y_include_zero = true;
  const std::vector<double> t = times(trace);
  // Colour says the arm, the dash says planned or commanded: four legend entries that
  // fit one row instead of one per line.
  plot.series.push_back({armName(trace, 0), {}, {}, armColor(0), 2, LineStyle::Solid});
  if (armsShown(trace) == 2) plot.series.push_back({armName(trace, 1), {}, {}, armColor(1), 2, LineStyle::Solid});
  plot.series.push_back({"planned", {}, {}, style::kMutedInk, 2, LineStyle::Dashed});
  plot.series.push_back({"commanded", {}, {}, style::kMutedInk, 2, LineStyle::Solid});
  for (int arm = 0; arm < armsShown(trace); ++arm) {
    Series planned{"", t, {}, armColor(arm), 2, LineStyle::Dashed};
    Series commanded{"", t, {}, armColor(arm), 2, LineStyle::Solid};
    for (const auto& sample : trace.samples) {
      planned.y.push_back(finiteOrNaN(sample.planned_speed[arm]));
      commanded.y.push_back(finiteOrNaN(sample.commanded_speed[arm]));
    }
    plot.series.push_back(std::move(planned));
    plot.series.push_back(std::move(commanded));
  }
  return plot;
}

LinePlot distancePlot(const sim::Trace& trace, double guard_clearance) {
  LinePlot plot;
  plot.title = armsShown(trace) == 2 ? "distance between the arms" : "distance to its body and itself";
  plot.x_label = "time [s]";
  plot.y_label = "distance [mm]";
  plot.y_include_zero = true;
  const std::vector<double> t = times(trace);
  Series truth{"true mesh distance", t, {}, style::kInk, 2, LineStyle::Solid};
  Series gap{"sphere gap", t, {}, style::controllerColor(trace.controller), 2, LineStyle::Dashed};
  bool any_truth = false;
  for (const auto& sample : trace.samples) {
    truth.y.push_back(finiteOrNaN(sample.true_distance * 1000.0));
    gap.y.push_back(finiteOrNaN(sample.sphere_gap * 1000.0));
    any_truth = any_truth || std::isfinite(sample.true_distance);
  }
  if (any_truth) plot.series.push_back(std::move(truth));
  plot.series.push_back(std::move(gap));
  plot.thresholds.push_back({0.0, "contact", style::kProblem, LineStyle::Solid});
  // Only the guarded controller keeps it; the line is drawn in every column as the reference.
  if (guard_clearance > 0)
    plot.thresholds.push_back({guard_clearance * 1000.0, "guard clearance " + formatMillimeters(guard_clearance),
                               style::kOther, LineStyle::Dashed});
  plot.bands.push_back({-1e9, 0.0, style::kProblem, 0.09, ""});
  return plot;
}

LinePlot pathPlot(const sim::Trace& trace, View view) {
  const ViewAxes axes = viewAxes(view);
  LinePlot plot;
  plot.title = std::string("end-effector paths, ") + viewLabel(view);
  plot.x_label = std::string(axes.right_name) + " [m]";
  plot.y_label = std::string(axes.up_name) + " [m]";
  plot.equal_aspect = true;
  for (int arm = 0; arm < armsShown(trace); ++arm) {
    Series path{armName(trace, arm), {}, {}, armColor(arm), 2, LineStyle::Solid};
    for (const auto& sample : trace.samples) {
      path.x.push_back(axes.right.dot(sample.ee[arm]));
      path.y.push_back(axes.up.dot(sample.ee[arm]));
    }
    if (!trace.samples.empty()) {
      plot.points.push_back({path.x.front(), path.y.front(), Marker::Circle, armColor(arm), 10, "start", ""});
    }
    plot.points.push_back({axes.right.dot(trace.targets[arm]), axes.up.dot(trace.targets[arm]), Marker::Star,
                           armColor(arm), 14, "target", ""});
    plot.series.push_back(std::move(path));
  }
  const int tick = closestApproachTick(trace);
  if (tick >= 0) {
    const auto& s = trace.samples[tick];
    for (int arm = 0; arm < armsShown(trace); ++arm)
      plot.points.push_back({axes.right.dot(s.ee[arm]), axes.up.dot(s.ee[arm]), Marker::Diamond, style::kHighlight, 12,
                             "closest approach", arm == 0 ? "t = " + formatSeconds(s.t) : ""});
  }
  return plot;
}

Image renderControllerGrid(const std::vector<const sim::Trace*>& runs, double beta_guard, double guard_clearance,
                           const std::string& title, int panel_w, int panel_h) {
  std::vector<LinePlot> beta, speed, distance;
  for (const auto* run : runs) {
    beta.push_back(betaPlot(*run, beta_guard));
    speed.push_back(speedPlot(*run));
    distance.push_back(distancePlot(*run, guard_clearance));
  }
  // β far from the threshold carries no information: clip the shared axis at 3.
  shareRange(beta, true, true, 3.0);
  shareRange(speed, true, true, std::numeric_limits<double>::infinity());
  shareRange(distance, true, true, std::numeric_limits<double>::infinity());
  for (auto* row : {&beta, &speed, &distance}) shareRange(*row, false, false, std::numeric_limits<double>::infinity());
  std::vector<std::vector<Image>> rows(3);
  for (size_t c = 0; c < runs.size(); ++c) {
    rows[0].push_back(renderLinePlot(beta[c], panel_w, panel_h));
    rows[1].push_back(renderLinePlot(speed[c], panel_w, panel_h));
    rows[2].push_back(renderLinePlot(distance[c], panel_w, panel_h));
  }
  return gridImage(rows, runs, title);
}

Image renderPathGrid(const std::vector<const sim::Trace*>& runs, const std::string& title, int panel_w, int panel_h) {
  std::vector<LinePlot> top, front;
  for (const auto* run : runs) {
    top.push_back(pathPlot(*run, View::Top));
    front.push_back(pathPlot(*run, View::Front));
  }
  for (auto* row : {&top, &front}) {
    shareRange(*row, true, false, std::numeric_limits<double>::infinity());
    shareRange(*row, false, false, std::numeric_limits<double>::infinity());
  }
  std::vector<std::vector<Image>> rows(2);
  for (size_t c = 0; c < runs.size(); ++c) {
    rows[0].push_back(renderLinePlot(top[c], panel_w, panel_h));
    rows[1].push_back(renderLinePlot(front[c], panel_w, panel_h));
  }
  return gridImage(rows, runs, title);
}

Image renderSnapshotStrip(const sim::Trace& trace, const config::ControlModel& model, const RobotBodies* bodies,
                          int count, int panel_px) {
  constexpr int kHeader = 74, kLabel = 44, kGap = 10, kRowLabel = 70;
  const int n = static_cast<int>(trace.samples.size());
  std::vector<int> ticks;
  if (n > 0 && model.arms.size() >= 2) {
    for (int k = 0; k < count; ++k) ticks.push_back(count == 1 ? 0 : static_cast<int>(std::lround(k * (n - 1.0) / (count - 1))));
    const int closest = closestApproachTick(trace);
    // The closest approach replaces the nearest evenly spaced instant.
    auto nearest = std::min_element(ticks.begin(), ticks.end(),
                                    [&](int a, int b) { return std::abs(a - closest) < std::abs(b - closest); });
    if (nearest != ticks.end()) *nearest = closest;
    std::sort(ticks.begin(), ticks.end());
    ticks.erase(std::unique(ticks.begin(), ticks.end()), ticks.end());
  }
  const auto ignored = ignoredLinkPairs(model);

  struct Snapshot {
    Scene scene;
    int tick = 0;
    double beta = std::numeric_limits<double>::infinity();
    int a = -1, b = -1;
    Eigen::Vector3d pa, pb;
  };
  std::vector<Snapshot> shots;
  for (int tick : ticks) {
    const auto& sample = trace.samples[tick];
    Snapshot shot;
    shot.tick = tick;
    if (bodies != nullptr) {
      shot.scene = bodies->scene(linkPoses(bodies->robot(), armJointValues(model, sample.q)), nullptr);
    }
    const ArmSpheres left = placeSpheres(model.arms[0], sample.q[0]);
    const ArmSpheres right = placeSpheres(model.arms[1], sample.q[1]);
    const SpherePair pair = closestSpherePair(left, right, ignored);
    shot.beta = pair.beta;
    shot.a = pair.a;
    shot.b = pair.b;
    auto addArm = [&](const ArmSpheres& arm, int side, int active) {
      for (size_t i = 0; i < arm.centers.size(); ++i) {
        SceneSphere s;
        s.center = arm.centers[i];
        s.radius = arm.radii[i];
        const bool is_active = static_cast<int>(i) == active;
        s.color = is_active ? style::kHighlight : armColor(side);
        s.fill_alpha = is_active ? 0.45 : 0.10;
        s.outline_width = is_active ? 2.5 : 1.0;
        if (!is_active) s.outline_color = armColor(side).mix(style::kBackground, 0.35);
        shot.scene.spheres.push_back(s);
      }
    };
    addArm(left, 0, shot.a);
    addArm(right, 1, shot.b);
    if (shot.a >= 0) {
      shot.pa = left.centers[shot.a];
      shot.pb = right.centers[shot.b];
    }
    shots.push_back(std::move(shot));
  }

  Eigen::AlignedBox3d bounds;
  for (const auto& shot : shots) bounds.extend(shot.scene.bounds());
  for (const auto& s : trace.samples)
    for (int arm = 0; arm < armsShown(trace); ++arm) bounds.extend(s.ee[arm]);
  for (int arm = 0; arm < armsShown(trace); ++arm) bounds.extend(trace.targets[arm]);
  const View views[] = {View::Top, View::Front};
  double scale = std::numeric_limits<double>::infinity();
  for (View v : views) scale = std::min(scale, OrthoCamera::fitScale(v, bounds, panel_px, panel_px, 14));
  const Eigen::Vector3d center = bounds.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(bounds.center());

  const int columns = std::max<int>(1, static_cast<int>(shots.size()));
  const int width = kRowLabel + columns * (panel_px + kGap) + kGap;
  const int height = kHeader + kLabel + 2 * (panel_px + kGap) + kGap;
  Image image(width, height, style::kBackground);
  drawText(image, "Snapshots: " + trace.scenario + ", controller " + trace.controller, 18, 14, Anchor::TopLeft,
           style::kTitle);
  drawText(image, "magenta: the sphere pair with the smallest beta, joined by a line; trails: end-effector paths so far",
           18, kHeader - 8, Anchor::BottomLeft, style::kNote);
  for (int r = 0; r < 2; ++r) {
    const int y = kHeader + kLabel + r * (panel_px + kGap);
    drawText(image, r == 0 ? "top" : "front", 14, y + panel_px / 2.0 - 10, Anchor::Left, style::kSubtitle);
    drawText(image, r == 0 ? "(X-Y)" : "(X-Z)", 14, y + panel_px / 2.0 + 12, Anchor::Left, style::kNote);
    for (size_t c = 0; c < shots.size(); ++c) {
      const Snapshot& shot = shots[c];
      const OrthoCamera camera(views[r], center, scale, panel_px, panel_px);
      RenderOptions options;
      options.axis_triad = c == 0;
      options.scale_bar = c == 0;
      Image view = renderView(shot.scene, camera, options);
      for (int arm = 0; arm < armsShown(trace); ++arm) {
        std::vector<Eigen::Vector2d> trail;
        for (int t = 0; t <= shot.tick; ++t) trail.push_back(camera.toPixel(trace.samples[t].ee[arm]));
        drawPolyline(view, trail, armColor(arm), 2);
        drawMarker(view, camera.toPixel(trace.targets[arm]), Marker::Star, 12, armColor(arm));
      }
      if (shot.a >= 0) {
        drawLine(view, camera.toPixel(shot.pa), camera.toPixel(shot.pb), style::kHighlight, 2);
        drawMarker(view, camera.toPixel(shot.pa), Marker::Circle, 6, style::kHighlight);
        drawMarker(view, camera.toPixel(shot.pb), Marker::Circle, 6, style::kHighlight);
      }
      drawRect(view, 0, 0, view.width - 1, view.height - 1, style::kPanelBorder, 1);
      const int x = kRowLabel + static_cast<int>(c) * (panel_px + kGap);
      paste(image, view, x, y);
      if (r == 0) {
        const auto& sample = trace.samples[shot.tick];
        const bool closest = shot.tick == closestApproachTick(trace);
        TextStyle head = style::kLabel;
        head.font = Font::Bold;
        drawText(image, "t = " + formatSeconds(sample.t) + (closest ? "  (closest)" : ""), x + 2, kHeader + 6,
                 Anchor::TopLeft, head);
        TextStyle info = style::kNote;
        if (shot.beta < 1.0) info.color = shot.beta <= 0 ? style::kProblem : style::kHighlight;
        std::string text = "beta_min " + formatFixed(shot.beta, 2);
        if (std::isfinite(sample.true_distance)) text += ", mesh " + formatMillimeters(sample.true_distance);
        drawText(image, text, x + 2, kHeader + 26, Anchor::TopLeft, info);
      }
    }
  }
  return image;
}

Image renderReversalHistogram(const std::vector<sim::RunMetrics>& runs, const std::vector<std::string>& controllers,
                              int width) {
  // Bins that separate a smooth run (0-2) from one that hesitates (3-10) and one that
  // chatters (over 10, the limit a real arm should not exceed).
  struct Bin {
    const char* label;
    int lo, hi;
  };
  static constexpr Bin kBins[] = {{"0", 0, 0},           {"1-2", 1, 2},         {"3-5", 3, 5},
                                  {"6-10", 6, 10},       {"11-20", 11, 20},     {"21-50", 21, 50},
                                  {"51-100", 51, 100},   {"over 100", 101, 1 << 30}};
  BarChart chart;
  chart.title = "Direction reversals per run (the most of either arm)";
  chart.value_label = "runs";
  chart.value_decimals = 0;
  for (const Bin& bin : kBins) chart.categories.push_back(std::string(bin.label) + " reversals");
  for (const std::string& controller : controllers) {
    BarSeries series{controller, std::vector<double>(std::size(kBins), 0.0), style::controllerColor(controller)};
    for (const sim::RunMetrics& run : runs) {
      if (run.controller != controller) continue;
      const int reversals = sim::runReversals(run);
      for (size_t b = 0; b < std::size(kBins); ++b)
        if (reversals >= kBins[b].lo && reversals <= kBins[b].hi) series.values[b] += 1.0;
    }
    chart.series.push_back(std::move(series));
  }
  return renderBarChart(chart, width);
}

}  // namespace sg::report

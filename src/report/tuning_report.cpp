#include "sphereguard/report/tuning_report.h"

#include <algorithm>
#include <cmath>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/report/canvas.h"
#include "sphereguard/report/format.h"
#include "sphereguard/report/html.h"
#include "sphereguard/report/plot.h"
#include "sphereguard/report/style.h"

namespace sg::report {
namespace {
using namespace style;

std::string reachedText(const sim::BatchScore& s) {
  return std::to_string(s.arms_reached) + "/" + std::to_string(s.arms_total);
}

std::string timeText(double seconds) { return std::isfinite(seconds) ? formatSeconds(seconds) : "n/a"; }

Image searchPlot(const sim::TuningResult& result) {
  LinePlot plot;
  plot.title = "Tuning search (" + std::to_string(result.screening) + " screening points, then " + result.algorithm +
               "): objective per evaluation";
  plot.x_label = "evaluation";
  plot.y_label = "mean time to target [s] (unreached: penalised)";
  Series best{"best feasible so far", {}, {}, kGood, 2, LineStyle::Solid};
  double best_cost = std::numeric_limits<double>::infinity();
  for (const auto& e : result.evaluations) {
    const double x = e.index;
    if (e.score.feasible) best_cost = std::min(best_cost, e.score.cost);
    best.x.push_back(x);
    best.y.push_back(std::isfinite(best_cost) ? best_cost : std::numeric_limits<double>::quiet_NaN());
    PointMarker p;
    p.x = x;
    p.y = e.score.cost;
    p.shape = !e.score.feasible ? Marker::Cross : e.screening ? Marker::Diamond : Marker::Circle;
    p.color = e.score.feasible ? kOurs : kProblem;
    p.size = 9;
    p.legend = !e.score.feasible ? "infeasible"
               : e.screening     ? "feasible, screening"
                                 : "feasible, local search";
    plot.points.push_back(p);
  }
  plot.series.push_back(best);
  if (!result.evaluations.empty()) {
    PointMarker start;
    start.x = 1;
    start.y = result.evaluations.front().score.cost;
    start.shape = Marker::Square;
    start.color = kInk;
    start.size = 12;
    start.legend = "start (the model's own setting)";
    plot.points.push_back(start);
  }
  plot.x_range = std::make_pair(0.0, static_cast<double>(std::max<size_t>(2, result.evaluations.size() + 1)));
  return renderLinePlot(plot, 900, 420);
}

// Three panels, one quantity each (own unit and scale): targets reached, mean time to
// target, minimum true distance; defaults and tuned on both batches.
Image holdoutChart(const TuningReportInput& input) {
  const sim::TuningResult& r = *input.result;
  auto share = [](const sim::BatchScore& s) { return s.arms_total > 0 ? 100.0 * s.arms_reached / s.arms_total : NAN; };
  auto time = [](const sim::BatchScore& s) { return s.mean_time_to_target; };
  auto mm = [](const sim::BatchScore& s) { return std::isfinite(s.min_distance) ? 1000 * s.min_distance : NAN; };
  struct Panel {
    std::string title, label;
    double (*value)(const sim::BatchScore&);
  };
  const Panel panels[] = {{"Targets reached", "arms that reached [%]", +share},
                          {"Time to target", "mean over arms that reached [s]", +time},
                          {"Clearance (required: " + formatMillimeters(input.clearance) + ")",
                           "min true mesh distance [mm]", +mm}};
  constexpr int kPanelWidth = 440;
  std::vector<Image> images;
  int height = 0;
  for (const Panel& panel : panels) {
    BarChart chart;
    chart.title = panel.title;
    chart.value_label = panel.label;
    chart.categories = {"training", "held-out"};
    chart.series.push_back({"defaults", {panel.value(r.initial_score), panel.value(input.holdout_default)}, kOther});
    chart.series.push_back({"tuned", {panel.value(r.best_score), panel.value(input.holdout_tuned)}, kOurs});
    chart.value_decimals = 1;
    images.push_back(renderBarChart(chart, kPanelWidth));
    height = std::max(height, images.back().height);
  }
  Image out(kPanelWidth * static_cast<int>(images.size()), height, kBackground);
  for (size_t i = 0; i < images.size(); ++i) paste(out, images[i], kPanelWidth * static_cast<int>(i), 0);
  return out;
}

}  // namespace

ReportFiles writeTuningReport(const TuningReportInput& input, const std::filesystem::path& report_dir) {
  if (input.result == nullptr) throw Error(ErrorKind::Internal, "writeTuningReport: no result");
  const sim::TuningResult& r = *input.result;
  const std::filesystem::path dir = report_dir / "tuning";
  ReportFiles files;

  std::string html = "<section id=\"tuning\">\n<h2>Tuning</h2>\n";
  html += "<p class=\"note\">" +
          htmlEscape("Searched rho, alpha, V_max and a margin scale per link position with " + r.algorithm + " over " +
                     std::to_string(r.initial_score.runs) + " training scenarios (" +
                     std::to_string(r.evaluations.size()) + " evaluations, " + formatFixed(r.wall_seconds, 1) +
                     " s; stopped: " + r.stop_reason + "). Required on every run: no mesh contact and a true clearance of at least " +
                     formatMillimeters(input.clearance) + ". The held-out batch (" + std::to_string(input.holdout_runs) +
                     " scenarios, another seed) was never seen by the search.") +
          "</p>\n";

  HtmlTable scores;
  scores.caption = "Results of the guarded controller, defaults vs tuned";
  scores.header = {"batch", "setting", "collisions", "targets reached", "mean time to target", "min true distance",
                   "objective"};
  auto row = [&](const std::string& batch, const std::string& setting, const sim::BatchScore& s) {
    const bool clear = !(s.min_distance < input.clearance);
    scores.rows.push_back({htmlEscape(batch), htmlEscape(setting),
                           s.collisions > 0 ? badCell(std::to_string(s.collisions)) : goodCell("0"),
                           htmlEscape(reachedText(s)), htmlEscape(timeText(s.mean_time_to_target)),
                           clear ? htmlEscape(formatMillimeters(s.min_distance)) : badCell(formatMillimeters(s.min_distance)),
                           htmlEscape(formatFixed(s.cost, 3) + " s")});
  };
  row("training", "defaults", r.initial_score);
  row("training", "tuned", r.best_score);
  row("held-out", "defaults", input.holdout_default);
  row("held-out", "tuned", input.holdout_tuned);
  html += scores.html();

  HtmlTable parameters;
  parameters.caption = "Parameters";
  parameters.header = {"parameter", "defaults", "tuned"};
  parameters.rows.push_back({"rho (repulsion threshold)", htmlEscape(formatMillimeters(r.initial.rho)),
                             htmlEscape(formatMillimeters(r.best.rho))});
  parameters.rows.push_back({"alpha (sigmoid shape)", formatFixed(r.initial.alpha, 2), formatFixed(r.best.alpha, 2)});
  parameters.rows.push_back(
      {"V_max", htmlEscape(formatFixed(r.initial.v_max, 3) + " m/s"), htmlEscape(formatFixed(r.best.v_max, 3) + " m/s")});
  for (size_t g = 0; g < r.groups.size(); ++g)
    parameters.rows.push_back({htmlEscape("margin scale, " + r.groups[g].name),
                               formatFixed(g < r.initial.margin_scale.size() ? r.initial.margin_scale[g] : 1.0, 2),
                               formatFixed(g < r.best.margin_scale.size() ? r.best.margin_scale[g] : 1.0, 2)});
  html += parameters.html();

  const auto search_png = dir / "search.png";
  writePng(search_png, searchPlot(r));
  files.images.push_back(search_png);
  html += htmlFigure(search_png.lexically_relative(report_dir).generic_string(),
                     "Objective of every evaluated setting; crosses violated the clearance constraint.");
  const auto holdout_png = dir / "holdout.png";
  writePng(holdout_png, holdoutChart(input));
  files.images.push_back(holdout_png);
  html += htmlFigure(holdout_png.lexically_relative(report_dir).generic_string(),
                     "Defaults (orange) and tuned (blue) on the training and held-out batches.");
  html += "</section>\n";
  writeFileAtomically(report_dir / kTuningSectionFile, html);
  files.index = writeIndex(report_dir, input.title.empty() ? "tuning report" : input.title);
  return files;
}

}  // namespace sg::report

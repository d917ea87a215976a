#include "sphereguard/report/report.h"

#include <algorithm>
#include <cmath>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/fit/cylinder_model.h"
#include "sphereguard/fit/metrics.h"
#include "sphereguard/common/parallel_for.h"
#include "sphereguard/fit/robot_fitter.h"
#include "sphereguard/report/canvas.h"
#include "sphereguard/report/format.h"
#include "sphereguard/report/html.h"
#include "sphereguard/report/link_figure.h"
#include "sphereguard/report/link_findings.h"
#include "sphereguard/report/plot.h"
#include "sphereguard/report/robot_figure.h"
#include "sphereguard/report/robot_scene.h"
#include "sphereguard/report/sim_figures.h"
#include "sphereguard/report/style.h"
#include "sphereguard/report/viewer.h"
#include "sphereguard/sim/metrics.h"

namespace sg::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool hasMetrics(const fit::LinkSpheres& link) { return link.metrics.n > 0 || link.spheres.empty(); }

fit::Metrics totalOf(const fit::SphereSet& set) {
  return set.total.n > 0 ? set.total : fit::totalMetrics(set.links);
}

std::string coverageCell(double coverage) {
  const std::string text = formatPercent(coverage);
  return coverage < 1.0 ? badCell(text) : htmlEscape(text);
}

std::string gapCell(double gap) {
  const std::string text = formatMillimeters(gap);
  return gap > LinkFindings::kCoverageTolerance ? badCell(text) : htmlEscape(text);
}

std::vector<std::string> metricCells(const fit::Metrics& m) {
  return {std::to_string(m.n),
          coverageCell(m.surface_coverage),
          gapCell(m.gap_max),
          gapCell(m.gap_p95),
          htmlEscape(formatFixed(m.excess_ratio, 3)),
          htmlEscape(formatFixed(m.volume_ratio, 3)),
          htmlEscape(formatMillimeters(m.protrusion_max))};
}

std::string relativeLink(const std::filesystem::path& file, const std::filesystem::path& dir) {
  return file.lexically_relative(dir).generic_string();
}

// The fit's lines of the verdict box: coverage pass or fail, and the links to look at first.
std::string fitVerdictHtml(const fit::SphereSet& spheres) {
  std::vector<std::string> uncovered, uncertified;
  const fit::LinkSpheres* worst_excess = nullptr;
  const fit::LinkSpheres* worst_protrusion = nullptr;
  size_t fitted = 0;
  for (const auto& link : spheres.links) {
    if (link.spheres.empty() || !hasMetrics(link)) continue;
    ++fitted;
    if (link.metrics.surface_coverage < 1.0) uncovered.push_back(link.link);
    if (link.metrics.certified_gap_bound > 0) uncertified.push_back(link.link);
    if (worst_excess == nullptr || link.metrics.excess_ratio > worst_excess->metrics.excess_ratio) worst_excess = &link;
    if (worst_protrusion == nullptr || link.metrics.protrusion_max > worst_protrusion->metrics.protrusion_max)
      worst_protrusion = &link;
  }
  auto linkTo = [](const fit::LinkSpheres& link) {
    return "<a href=\"#link-" + htmlEscape(safeFileName(link.link)) + "\">" + htmlEscape(link.link) + "</a>";
  };
  auto names = [](const std::vector<std::string>& list) {
    std::string out;
    for (const auto& n : list) out += (out.empty() ? "" : ", ") + n;
    return htmlEscape(out);
  };
  std::string html = "<h3>Sphere model</h3>\n<ul>\n";
  if (fitted == 0) {
    html += "<li>" + badCell("no link has evaluated spheres") + "</li>\n";
  } else if (uncovered.empty()) {
    html += "<li>Coverage: " + goodCell("pass") + ", every surface sample of all " + std::to_string(fitted) +
            " links lies inside a sphere" +
            (uncertified.empty() ? std::string(", and the certification found no gap anywhere on the surface")
                                 : "; not certified on " + names(uncertified)) +
            ".</li>\n";
  } else {
    html += "<li>Coverage: " + badCell("fail") + " on " + std::to_string(uncovered.size()) + " of " +
            std::to_string(fitted) + " links: " + names(uncovered) + ".</li>\n";
  }
  if (worst_excess != nullptr)
    html += "<li>Largest excess ratio: " + linkTo(*worst_excess) + ", " +
            htmlEscape(formatFixed(worst_excess->metrics.excess_ratio, 3)) + " (whole robot " +
            htmlEscape(formatFixed(totalOf(spheres).excess_ratio, 3)) + ").</li>\n";
  if (worst_protrusion != nullptr)
    html += "<li>Largest protrusion past the surface: " + linkTo(*worst_protrusion) + ", " +
            htmlEscape(formatMillimeters(worst_protrusion->metrics.protrusion_max)) + ".</li>\n";
  return html + "</ul>\n";
}

}  // namespace

FitReportInput prepareFitReport(const robot::RobotModel& robot, robot::GeometryKind geometry, fit::SphereSet ours,
                                std::optional<fit::SphereSet> compare, const std::string& compare_label,
                                uint64_t seed, int threads) {
  FitReportInput input;
  input.robot = &robot;
  input.geometry = geometry;
  input.compare_label = compare_label;
  input.threads = threads;
  const bool ours_evaluated = std::all_of(ours.links.begin(), ours.links.end(), hasMetrics);
  input.spheres = ours_evaluated ? std::move(ours) : fit::evaluateSphereSet(robot, ours, geometry, seed, {}, threads);
  if (compare) input.compare = fit::evaluateSphereSet(robot, *compare, geometry, seed, {}, threads);

  fit::SphereSet cylinder;
  cylinder.source = "cylinder model (DESIGN 2.1)";
  cylinder.links.resize(input.spheres.links.size());
  parallelFor(input.spheres.links.size(), threads, [&](size_t i) {
    const fit::LinkSpheres& link = input.spheres.links[i];
    fit::LinkSpheres& out = cylinder.links[i];
    out.link = link.link;
    out.method = "cylinder";
    if (link.spheres.empty()) return;
    const geometry::MeshShape shape = fit::linkShape(robot, link.link, geometry);
    out.spheres = fit::cylinderModel(shape, static_cast<int>(link.spheres.size()));
    out.metrics = fit::evaluate(shape, out.spheres, seed);
    out.solid = shape.solidKind();
  });
  cylinder.total = fit::totalMetrics(cylinder.links);
  input.cylinder = std::move(cylinder);
  return input;
}

namespace {

// Excess ratio per link, every set side by side.
Image renderExcessChart(const FitReportInput& input) {
  BarChart chart;
  chart.title = "Approximation error per link (lower is tighter)";
  chart.value_label = "excess ratio = vol(spheres outside the geometry) / vol(geometry)";
  BarSeries ours{"sphereguard (optimized)", {}, style::kOurs};
  BarSeries cylinder{"cylinder model (paper)", {}, style::kCylinder};
  BarSeries compared{input.compare_label, {}, style::kOther};
  for (const auto& link : input.spheres.links) {
    chart.categories.push_back(link.link);
    ours.values.push_back(hasMetrics(link) ? link.metrics.excess_ratio : kNaN);
    const fit::LinkSpheres* c = input.cylinder ? input.cylinder->find(link.link) : nullptr;
    cylinder.values.push_back(c != nullptr && !c->spheres.empty() ? c->metrics.excess_ratio : kNaN);
    const fit::LinkSpheres* o = input.compare ? input.compare->find(link.link) : nullptr;
    compared.values.push_back(o != nullptr && !o->spheres.empty() ? o->metrics.excess_ratio : kNaN);
  }
  if (input.cylinder) chart.series.push_back(cylinder);
  chart.series.push_back(ours);
  if (input.compare) chart.series.push_back(compared);
  return renderBarChart(chart, 1100);
}

// The per-link figures and what they found, index by index of input.spheres.links.
struct LinkFigureResults {
  std::vector<std::filesystem::path> pngs;
  std::vector<LinkFindings> ours, cylinder, compare;  // each set's findings (empty where it has no spheres)
  std::vector<std::string> solids;                    // "closed", "holes filled (2)", "convex hull", "unusable"
};

LinkFigureResults writeLinkFigures(const FitReportInput& input, const std::filesystem::path& fit_dir) {
  const robot::RobotModel& robot = *input.robot;
  const std::string geometry_name = robot::geometryKindName(input.geometry);
  const size_t count = input.spheres.links.size();
  LinkFigureResults out{std::vector<std::filesystem::path>(count), std::vector<LinkFindings>(count),
                        std::vector<LinkFindings>(count), std::vector<LinkFindings>(count),
                        std::vector<std::string>(count, "unusable")};
  parallelFor(count, input.threads, [&](size_t i) {
    const fit::LinkSpheres& link = input.spheres.links[i];
    const robot::Mesh mesh = robot.rigidBodyMesh(link.link, input.geometry);
    std::optional<geometry::MeshShape> shape;
    try {
      shape.emplace(fit::linkShape(robot, link.link, input.geometry));
      out.solids[i] = shape->solidKind();
      if (shape->repair().filled_holes > 0) out.solids[i] += " (" + std::to_string(shape->repair().filled_holes) + ")";
    } catch (const Error&) {
      // No usable solid: the figure still shows the mesh and spheres, without the marks.
    }
    LinkFigure figure;
    figure.link = link.link;
    figure.subtitle = geometry_name + " geometry in the link frame; all views at one scale";
    figure.mesh = &mesh;
    auto addRow = [&](const fit::LinkSpheres& set, const std::string& label, Color accent, LinkFindings& findings) {
      LinkFigureRow row;
      row.label = label;
      row.accent = accent;
      row.spheres = set.spheres;
      row.metrics = set.metrics;
      row.has_metrics = hasMetrics(set) && !set.spheres.empty();
      if (shape) row.findings = findLinkFindings(*shape, set.spheres);
      findings = row.findings;
      figure.rows.push_back(std::move(row));
    };
    const fit::LinkSpheres* c = input.cylinder ? input.cylinder->find(link.link) : nullptr;
    if (c != nullptr && !c->spheres.empty()) addRow(*c, "cylinder model", style::kCylinder, out.cylinder[i]);
    addRow(link, "optimized", style::kOurs, out.ours[i]);
    const fit::LinkSpheres* o = input.compare ? input.compare->find(link.link) : nullptr;
    if (o != nullptr && !o->spheres.empty()) addRow(*o, input.compare_label, style::kOther, out.compare[i]);
    out.pngs[i] = fit_dir / ("link_" + safeFileName(link.link) + ".png");
    writePng(out.pngs[i], renderLinkFigure(figure));
  });
  return out;
}

// Whole-robot totals of every set.
std::string fitSummaryHtml(const FitReportInput& input) {
  const robot::RobotModel& robot = *input.robot;
  const std::string robot_name = robot.name().empty() ? "robot" : robot.name();
  std::string html = "<p class=\"note\">Spheres of " + htmlEscape(robot_name) + " (" +
                     htmlEscape(robot::geometryKindName(input.geometry)) + " geometry, URDF " +
                     htmlEscape(robot.urdfPath().filename().string()) +
                     "). Coverage counts surface samples within 0.1 mm of a sphere; the excess ratio is the volume the "
                     "spheres add outside the geometry, relative to the geometry's volume. The solid is the link's own "
                     "closed surface; an open one is closed by filling its holes (how many in brackets) when that makes "
                     "it watertight and not a thin skin, else its convex hull stands in for inside tests.</p>\n";
  HtmlTable summary;
  summary.caption = "Whole robot (volumes summed over links, worst cases as maxima)";
  summary.header = {"set", "spheres", "surface coverage", "gap max", "gap p95", "excess ratio", "volume ratio",
                    "protrusion max"};
  auto addSummary = [&](const std::string& name, const fit::SphereSet& set) {
    std::vector<std::string> row{htmlEscape(name)};
    const auto cells = metricCells(totalOf(set));
    row.insert(row.end(), cells.begin(), cells.end());
    summary.rows.push_back(row);
  };
  addSummary("sphereguard (" + (input.spheres.source.empty() ? std::string("optimized") : input.spheres.source) + ")",
             input.spheres);
  if (input.cylinder) addSummary("cylinder model (paper)", *input.cylinder);
  if (input.compare) addSummary(input.compare_label, *input.compare);
  return html + summary.html();
}

// The per-link table, ranked by excess ratio, without the columns that are zero throughout.
std::string linkTableHtml(const FitReportInput& input, const LinkFigureResults& figures) {
  HtmlTable table;
  table.caption = "Per link (sphereguard's fit), ranked by excess ratio, worst first; click a link for its figure";
  table.header = {"link", "spheres", "surface coverage", "gap max", "gap p95", "excess ratio", "volume ratio",
                  "protrusion max", "worst gap found", "solid"};
  if (input.cylinder) table.header.push_back("cylinder excess");
  if (input.compare) table.header.push_back(input.compare_label + " excess");
  std::vector<size_t> ranked(input.spheres.links.size());
  for (size_t i = 0; i < ranked.size(); ++i) ranked[i] = i;
  std::stable_sort(ranked.begin(), ranked.end(), [&](size_t a, size_t b) {
    return input.spheres.links[a].metrics.excess_ratio > input.spheres.links[b].metrics.excess_ratio;
  });
  auto excessOf = [](const std::optional<fit::SphereSet>& set, const std::string& link) {
    const fit::LinkSpheres* l = set ? set->find(link) : nullptr;
    return htmlEscape(l != nullptr && !l->spheres.empty() ? formatFixed(l->metrics.excess_ratio, 3) : "n/a");
  };
  for (const size_t i : ranked) {
    const auto& link = input.spheres.links[i];
    std::vector<std::string> row{"<a href=\"#link-" + htmlEscape(safeFileName(link.link)) + "\">" +
                                 htmlEscape(link.link) + "</a>"};
    const auto cells = metricCells(link.metrics);
    row.insert(row.end(), cells.begin(), cells.end());
    row.push_back(gapCell(figures.ours[i].worst_gap));
    row.push_back(htmlEscape(figures.solids[i]));
    if (input.cylinder) row.push_back(excessOf(input.cylinder, link.link));
    if (input.compare) row.push_back(excessOf(input.compare, link.link));
    table.rows.push_back(row);
  }
  const std::vector<std::string> zero_columns = table.dropZeroColumns(1);
  std::string html = table.html();
  if (!zero_columns.empty()) {
    std::string names;
    for (const auto& c : zero_columns) names += (names.empty() ? "" : ", ") + c;
    html += "<p class=\"note\">Zero on every link, so left out of the table: " + htmlEscape(names) + ".</p>\n";
  }
  return html;
}

// Every set with its findings, for the 3D viewer.
std::vector<ViewerSphereSet> viewerSets(const FitReportInput& input, const LinkFigureResults& figures) {
  std::vector<ViewerSphereSet> sets;
  auto add = [&](const std::string& name, const fit::SphereSet& set, const std::vector<LinkFindings>& found) {
    ViewerSphereSet v{name, &set, {}};
    for (size_t i = 0; i < input.spheres.links.size(); ++i) v.findings[input.spheres.links[i].link] = found[i];
    sets.push_back(std::move(v));
  };
  add("sphereguard (optimized)", input.spheres, figures.ours);
  if (input.cylinder) add("cylinder model (paper)", *input.cylinder, figures.cylinder);
  if (input.compare) add(input.compare_label, *input.compare, figures.compare);
  return sets;
}

}  // namespace

ReportFiles writeFitReport(const FitReportInput& input, const std::filesystem::path& report_dir) {
  if (input.robot == nullptr) throw Error(ErrorKind::Internal, "writeFitReport: no robot model");
  const robot::RobotModel& robot = *input.robot;
  const std::filesystem::path fit_dir = report_dir / "fit";
  ReportFiles files;
  const std::string robot_name = robot.name().empty() ? "robot" : robot.name();

  // The figures: whole robot, excess per link, one per link.
  const RobotBodies bodies(robot, input.geometry);
  const auto poses = linkPoses(robot, input.joint_values);
  const auto robot_png = fit_dir / "robot.png";
  writePng(robot_png, renderRobotFigure(bodies, poses, &input.spheres, robot_name + ": all spheres",
                                        input.configuration_label + ", " + robot::geometryKindName(input.geometry) +
                                            " geometry, spheres coloured by link"));
  const auto chart_png = fit_dir / "excess_ratio.png";
  writePng(chart_png, renderExcessChart(input));
  const LinkFigureResults figures = writeLinkFigures(input, fit_dir);
  files.images = {robot_png, chart_png};
  files.images.insert(files.images.end(), figures.pngs.begin(), figures.pngs.end());

  // The section, the verdict and the provenance.
  std::string html = "<section id=\"fit-summary\">\n<h2>Sphere model</h2>\n" + fitSummaryHtml(input);
  html += "</section>\n<section id=\"robot\">\n<h2>Robot</h2>\n";
  html += htmlFigure(relativeLink(robot_png, report_dir), "All spheres at the " + input.configuration_label + ".");
  html += htmlFigure(relativeLink(chart_png, report_dir), "Excess ratio per link, every set on the same geometry.");
  html += "</section>\n<section id=\"links\">\n<h2>Links</h2>\n" + linkTableHtml(input, figures);
  html += "<p class=\"note\">In each figure: a magenta cross marks the worst uncovered surface point, a red "
          "outline the sphere whose cap sticks out of the geometry farthest (the red line runs to the nearest "
          "surface point).</p>\n";
  for (size_t i = 0; i < input.spheres.links.size(); ++i) {
    const auto& link = input.spheres.links[i];
    html += "<h3>" + htmlEscape(link.link) + "</h3>\n";
    html += htmlFigure(relativeLink(figures.pngs[i], report_dir),
                       link.link + ": " + std::to_string(link.spheres.size()) + " spheres" +
                           (link.method.empty() ? "" : ", " + link.method),
                       "link-" + safeFileName(link.link));
  }
  html += "</section>\n";
  writeFileAtomically(report_dir / kFitSectionFile, html);
  writeFileAtomically(report_dir / kFitVerdictFile, fitVerdictHtml(input.spheres));
  writeFileAtomically(report_dir / kFitProvenanceFile, provenanceHtml("How the sphere model was made", input.provenance));

  // With a simulation section beside it the page is the robot's whole report.
  std::string title = input.title.empty() ? robot_name + " sphere model" : input.title;
  if (std::filesystem::exists(report_dir / kSimSectionFile)) title = robot_name + " report";
  writeFileAtomically(report_dir / kViewerFitData,
                      viewerFitData(bodies, poses, viewerSets(input, figures), title, input.configuration_label));
  files.viewer = writeViewer(report_dir, title);
  files.index = writeIndex(report_dir, title);
  return files;
}

// The batch's smoothness: a table per controller and the reversal histogram.
std::string smoothnessSection(const sim::ValidationResult& validation, const std::filesystem::path& report_dir,
                              const std::filesystem::path& sim_dir, ReportFiles& files) {
  std::string html = "<h3>Smoothness of the commands (" + std::to_string(validation.scenarios.size()) + " scenarios)</h3>\n";
  HtmlTable table;
  table.caption = "Per run: reversals are the sign changes of an arm's progress toward its target (the most of either "
                  "arm); rms jerk is the worse arm's tool jerk; acceleration is the largest commanded joint "
                  "acceleration as a fraction of its limit, and the ticks above a limit.";
  table.header = {"controller", "reversals median", "reversals p95", "reversals max", "rms jerk median", "rms jerk p95",
                  "acceleration / limit", "ticks above a limit"};
  std::vector<std::string> controllers;
  for (const auto& s : validation.summaries) {
    controllers.push_back(s.controller);
    table.rows.push_back({htmlEscape(s.controller), formatFixed(s.reversals_median, 0), formatFixed(s.reversals_p95, 0),
                          s.reversals_max > 10 ? badCell(std::to_string(s.reversals_max)) : std::to_string(s.reversals_max),
                          formatFixed(s.jerk_median, 1) + " m/s³", formatFixed(s.jerk_p95, 1) + " m/s³",
                          std::isnan(s.max_acceleration_ratio) ? std::string("n/a") : formatFixed(s.max_acceleration_ratio, 2),
                          s.acceleration_violations > 0 ? badCell(std::to_string(s.acceleration_violations))
                                                        : std::to_string(s.acceleration_violations)});
  }
  html += table.html();
  const auto histogram_png = sim_dir / "reversals.png";
  writePng(histogram_png, renderReversalHistogram(validation.runs, controllers));
  files.images.push_back(histogram_png);
  html += htmlFigure(relativeLink(histogram_png, report_dir),
                     "How many runs of the batch reversed direction how often, per controller.");
  return html;
}

// The simulation's lines of the verdict box: the batch summary of `validate` when there is
// one (what the log prints), else the runs of the page's scenarios per controller.
std::string simVerdictHtml(const SimReportInput& input) {
  std::string html = "<h3>Simulation</h3>\n";
  if (input.validation != nullptr) {
    const sim::ValidationResult& v = *input.validation;
    const bool sequential = !v.sequential.empty();
    size_t solvable = 0;
    for (const auto o : v.sequential) solvable += o != sim::SequentialOrder::Neither ? 1 : 0;
    HtmlTable table;
    table.caption = "Validation batch: " + std::to_string(v.scenarios.size()) + " scenarios per controller" +
                    (sequential ? ", " + std::to_string(solvable) +
                                      " of them sequentially solvable (one arm, then the other, gets there without contact)"
                                : std::string());
    table.header = {"controller", "runs", "collisions", "success"};
    if (sequential) table.header.push_back("success, sequentially solvable");
    for (const char* h : {"min mesh distance", "mean time to target", "oscillations", "stalls", "min beta"})
      table.header.push_back(h);
    for (const auto& s : v.summaries) {
      std::vector<std::string> row{htmlEscape(s.controller), std::to_string(s.runs),
                                   s.collisions > 0 ? badCell(std::to_string(s.collisions)) : goodCell("0"),
                                   htmlEscape(formatPercent(s.success_rate))};
      if (sequential)
        row.push_back(htmlEscape(std::isnan(s.sequential_success_rate) ? std::string("n/a")
                                                                       : formatPercent(s.sequential_success_rate)));
      row.push_back(htmlEscape(formatMillimeters(s.min_distance)));
      row.push_back(htmlEscape(std::isfinite(s.mean_time_to_target) ? formatSeconds(s.mean_time_to_target) : "n/a"));
      row.push_back(std::to_string(s.oscillations));
      row.push_back(std::to_string(s.stalls));
      row.push_back(htmlEscape(formatFixed(s.min_beta, 2)));
      table.rows.push_back(std::move(row));
    }
    html += table.html();
    return html;
  }
  HtmlTable table;
  table.caption = "The scenarios on this page, per controller";
  table.header = {"controller", "runs", "collisions", "reached"};
  std::vector<std::string> controllers;
  for (const auto& t : input.traces)
    if (std::find(controllers.begin(), controllers.end(), t.controller) == controllers.end()) controllers.push_back(t.controller);
  for (const auto& c : controllers) {
    int runs = 0, collisions = 0, reached = 0;
    for (const auto& t : input.traces) {
      if (t.controller != c) continue;
      const sim::RunMetrics m = sim::computeMetrics(t);
      ++runs;
      collisions += m.collision_ticks > 0 ? 1 : 0;
      reached += m.success ? 1 : 0;
    }
    table.rows.push_back({htmlEscape(c), std::to_string(runs),
                          collisions > 0 ? badCell(std::to_string(collisions)) : goodCell("0"), std::to_string(reached)});
  }
  return html + table.html();
}

// What the simulation tables' words mean.
std::string simTermsHtml(const sim::MetricsParameters& options, double rate_hz) {
  return "<dl class=\"terms\">\n"
         "<dt>result</dt><dd>reached: both arms ended within " + htmlEscape(formatMillimeters(options.tolerance)) +
         " of their targets and the meshes never touched; collision: the real meshes touched at least once.</dd>\n"
         "<dt>collision ticks</dt><dd>control ticks (" + htmlEscape(formatFixed(rate_hz, 0)) +
         " per second) at which the true mesh distance was zero or less.</dd>\n"
         "<dt>min mesh distance</dt><dd>the smallest true distance between the two arms' link meshes over the run.</dd>\n"
         "<dt>min sphere gap</dt><dd>the smallest surface-to-surface gap between a sphere of one arm and one of the "
         "other.</dd>\n"
         "<dt>beta</dt><dd>sensitivity index of a sphere pair: gap divided by the pair's summed margins; repulsion acts "
         "below 1, at 0 the spheres touch.</dd>\n"
         "<dt>oscillations</dt><dd>direction reversals, summed over both arms: how often an arm's progress toward its "
         "target changed sign, ignoring progress slower than " +
         htmlEscape(formatFixed(options.oscillation_threshold * 1000, 0)) + " mm/s.</dd>\n"
         "<dt>stalls</dt><dd>episodes, summed over both arms, in which an arm away from its target got less than " +
         htmlEscape(formatMillimeters(options.stall_progress)) + " closer in " +
         htmlEscape(formatSeconds(options.stall_window)) + ".</dd>\n"
         "<dt>time to target</dt><dd>when both arms had reached their targets.</dd>\n"
         "</dl>\n";
}

ReportFiles writeSimReport(const SimReportInput& input, const std::filesystem::path& report_dir) {
  if (input.model == nullptr) throw Error(ErrorKind::Internal, "writeSimReport: no control model");
  const std::filesystem::path sim_dir = report_dir / "sim";
  ReportFiles files;
  std::optional<RobotBodies> bodies;
  if (input.robot != nullptr) bodies.emplace(*input.robot, input.geometry);

  std::vector<std::string> scenarios;
  for (const auto& t : input.traces)
    if (std::find(scenarios.begin(), scenarios.end(), t.scenario) == scenarios.end()) scenarios.push_back(t.scenario);

  const double beta_guard = input.model->controller.beta_guard;
  std::string html = "<section id=\"simulation\">\n<h2>Simulation</h2>\n";
  html += "<p class=\"note\">Both arms driven to conflicting targets, one column per controller. beta is the "
          "sensitivity index of the closest sphere pair: repulsion acts below 1, and at 0 the spheres touch. The guard "
          "(guarded mode) checks every pair under the command and takes those the command would bring too close, or "
          "whose worst-case index after one tick falls below beta_guard = " +
          htmlEscape(formatFixed(beta_guard, 2)) +
          " (dashed). The true mesh distance is the ground truth on the real link meshes.";
  const double guard_clearance = input.model->controller.guard_clearance;
  if (guard_clearance > 0)
    html += " The guard keeps every guarded sphere gap at least its clearance, " +
            htmlEscape(formatMillimeters(guard_clearance)) +
            " (dashed in the distance row), for the tick and one late tick, and under acceleration limits along the "
            "path on which both arms would brake.";
  html += "</p>\n";
  html += simTermsHtml(sim::MetricsParameters{}, input.model->controller.rate_hz);
  if (input.validation != nullptr) html += smoothnessSection(*input.validation, report_dir, sim_dir, files);
  for (const auto& scenario : scenarios) {
    std::vector<const sim::Trace*> runs;
    for (const auto& t : input.traces)
      if (t.scenario == scenario) runs.push_back(&t);
    const std::string stem = safeFileName(scenario);
    html += "<h3>Scenario " + htmlEscape(scenario) + "</h3>\n";

    HtmlTable table;
    table.header = {"controller", "result", "collision ticks", "min mesh distance", "min sphere gap", "min beta",
                    "time to target", "oscillations", "stalls"};
    for (const auto* run : runs) {
      const sim::RunMetrics m = sim::computeMetrics(*run);
      const bool collided = m.collision_ticks > 0;
      table.rows.push_back(
          {htmlEscape(run->controller),
           collided ? badCell("collision") : (m.success ? goodCell("reached") : htmlEscape("not reached")),
           collided ? badCell(std::to_string(m.collision_ticks)) : std::to_string(m.collision_ticks),
           htmlEscape(formatMillimeters(m.min_distance)), htmlEscape(formatMillimeters(m.min_sphere_gap)),
           htmlEscape(formatFixed(m.min_beta, 2)),
           htmlEscape(std::isfinite(m.time_to_target) ? formatSeconds(m.time_to_target) : "n/a"),
           std::to_string(m.arms[0].oscillations + m.arms[1].oscillations),
           std::to_string(m.arms[0].stalls + m.arms[1].stalls)});
    }
    html += table.html();

    const auto grid_png = sim_dir / (stem + "_grid.png");
    writePng(grid_png, renderControllerGrid(runs, beta_guard, input.model->controller.guard_clearance, "Scenario " + scenario + ": index, speed, distance"));
    files.images.push_back(grid_png);
    html += htmlFigure(relativeLink(grid_png, report_dir),
                       "beta_min with its thresholds, planned (dashed) vs commanded (solid) end-effector speed, and "
                       "true mesh distance vs sphere gap; same axes along each row.");
    const auto paths_png = sim_dir / (stem + "_paths.png");
    writePng(paths_png, renderPathGrid(runs, "Scenario " + scenario + ": end-effector paths"));
    files.images.push_back(paths_png);
    html += htmlFigure(relativeLink(paths_png, report_dir),
                       "End-effector paths from start (circle) to target (star); the diamonds mark both end "
                       "effectors at the closest approach of the arms.");
    for (const auto* run : runs) {
      const auto snap_png = sim_dir / (stem + "_" + safeFileName(run->controller) + "_snapshots.png");
      writePng(snap_png, renderSnapshotStrip(*run, *input.model, bodies ? &*bodies : nullptr, input.snapshots));
      files.images.push_back(snap_png);
      html += htmlFigure(relativeLink(snap_png, report_dir), "Snapshots, controller " + run->controller + ".");
    }
  }
  html += "</section>\n";
  writeFileAtomically(report_dir / kSimSectionFile, html);
  writeFileAtomically(report_dir / kSimVerdictFile, simVerdictHtml(input));
  writeFileAtomically(report_dir / kSimProvenanceFile, provenanceHtml("How the simulation was run", input.provenance));
  writeFileAtomically(report_dir / kViewerSimData, viewerSimData(*input.model, bodies ? &*bodies : nullptr, input.traces));
  const std::string robot_name = input.model->robot_name.empty() ? "robot" : input.model->robot_name;
  std::string title = input.title.empty() ? robot_name + " report" : input.title;
  // With a fit section beside it the page is the robot's whole report.
  if (std::filesystem::exists(report_dir / kFitSectionFile)) title = robot_name + " report";
  files.viewer = writeViewer(report_dir, title);
  files.index = writeIndex(report_dir, title);
  return files;
}

}  // namespace sg::report

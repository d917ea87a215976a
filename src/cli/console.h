#pragma once
// What several commands print the same way: a built control model's summary, warnings, the
// home pose's note, and the report files written.
#include <ostream>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/report/report.h"
#include "sphereguard/report/report_requests.h"

namespace sg::sim {
class ScenarioSet;
}

namespace sg::cli {

// "arm left: 7 joints, 24 spheres; body: 3 spheres; ignored pairs: 12 adjacent, ..."
void printModelSummary(std::ostream& out, const config::ControlModel& model);
// One "sphereguard: warning: ..." line each on stderr (stdout flushed first, so that the two
// interleave in order).
void printWarnings(const std::vector<std::string>& warnings);

// sim, validate and tune: prints where the home pose came from; warns when some sphere pair
// already repels there.
void warnIfRepulsingAtHome(const config::ControlModel& model, const sim::ScenarioSet& scenarios);

// "report: wrote N images and INDEX", and the 3D viewer or why there is none.
void printReportFiles(const report::ReportFiles& files);

// fit and report: the fit section of the report with this run's provenance, saying what it
// evaluates and what it wrote.
void writeAndPrintFitReport(report::FitReportRequest request);

}  // namespace sg::cli

#include "sphereguard/cli/console.h"

#include <iostream>
#include <map>

#include "sphereguard/cli/provenance.h"
#include "sphereguard/report/viewer.h"
#include "sphereguard/sim/home_check.h"

namespace sg::cli {

void printModelSummary(std::ostream& out, const config::ControlModel& model) {
  for (const auto& arm : model.arms)
    out << "  arm " << arm.name << ": " << arm.chain.baseLink() << " -> " << arm.chain.tipLink() << ", "
        << arm.chain.dof() << " joints, " << arm.spheres.size() << " control spheres\n";
  out << "  body: " << model.body.size() << " static spheres on " << model.body_links.size() << " links\n";
  std::map<std::string, int> reasons;
  for (const auto& p : model.ignored_pairs) ++reasons[p.reason];
  out << "  ignored link pairs: " << model.ignored_pairs.size();
  std::string sep = " (";
  for (const auto& [reason, count] : reasons) {
    out << sep << count << " " << reason;
    sep = ", ";
  }
  out << (reasons.empty() ? "" : ")") << "\n";
}

void printWarnings(const std::vector<std::string>& warnings) {
  std::cout.flush();
  for (const auto& w : warnings) std::cerr << "sphereguard: warning: " << w << "\n";
}

void warnIfRepulsingAtHome(const config::ControlModel& model, const sim::ScenarioSet& scenarios) {
  std::cout << "home pose: " << scenarios.homeNote() << "\n";
  if (const auto repulsion = sim::repulsionAtHome(model, scenarios)) printWarnings({sim::homeRepulsionWarning(*repulsion)});
}

void printReportFiles(const report::ReportFiles& files) {
  std::cout << "report: wrote " << files.images.size() << " images and " << files.index.string() << "\n";
  if (!files.viewer.empty())
    std::cout << "report: 3D viewer " << files.viewer.string() << "\n";
  else
    std::cerr << "warning: report: no 3D viewer: " << report::viewerUnavailableReason() << "\n";
}

void writeAndPrintFitReport(report::FitReportRequest request) {
  if (request.model != nullptr)
    std::cout << "report: evaluating the sphere sets on " << request.model->name() << "'s "
              << robot::geometryKindName(request.geometry) << " geometry..." << std::endl;
  request.provenance = runProvenance();
  printReportFiles(report::writeFitReportFor(request));
}

}  // namespace sg::cli

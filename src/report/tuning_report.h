#pragma once
// The report's tuning section (`sphereguard tune`): how the search went, and the defaults
// against the tuned setting on the training batch and on the held-out batch.
//
//   REPORT_DIR/tuning/search.png    objective per evaluation (feasible / infeasible), best so far
//   REPORT_DIR/tuning/holdout.png   defaults vs tuned on both batches: targets reached, time, clearance
#include <filesystem>
#include <string>

#include "sphereguard/report/report.h"
#include "sphereguard/sim/tuner.h"

namespace sg::report {

struct TuningReportInput {
  const sim::TuningResult* result = nullptr;  // required
  sim::BatchScore holdout_default;            // the model's own setting on the held-out batch
  sim::BatchScore holdout_tuned;
  int holdout_runs = 0;
  double clearance = 0.01;                    // [m] required minimum true distance
  std::string title;                          // page title when no other section names it
};

ReportFiles writeTuningReport(const TuningReportInput& input, const std::filesystem::path& report_dir);

}  // namespace sg::report

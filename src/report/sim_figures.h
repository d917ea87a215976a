#pragma once
// Pictures of simulated runs (sim::Trace): β_min with its thresholds, planned vs commanded
// end-effector speed, true mesh distance vs sphere gap, end-effector paths in two planes,
// each as a grid with one column per controller (same axes along a row, so columns compare
// at a glance), and a strip of snapshots of both arms with the active sphere pair.
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/report/canvas.h"
#include "sphereguard/report/plot.h"
#include "sphereguard/report/renderer.h"
#include "sphereguard/report/robot_scene.h"
#include "sphereguard/sim/metrics.h"
#include "sphereguard/sim/trace.h"

namespace sg::report {

// One panel each; `y_range` (optional) fixes the vertical axis so panels can share it.
LinePlot betaPlot(const sim::Trace& trace, double beta_guard);
LinePlot speedPlot(const sim::Trace& trace);
// guard_clearance > 0 draws the sphere gap the guard keeps (controller.guard_clearance).
LinePlot distancePlot(const sim::Trace& trace, double guard_clearance = 0);
LinePlot pathPlot(const sim::Trace& trace, View view);  // Top: X-Y, Front: X-Z, Side: Y-Z

// Tick of the closest approach: smallest true mesh distance, or the smallest sphere gap
// when the run has no ground truth; −1 for an empty trace.
int closestApproachTick(const sim::Trace& trace);

// Rows β_min / speeds / distances, one column per run (typically one scenario, several controllers).
Image renderControllerGrid(const std::vector<const sim::Trace*>& runs, double beta_guard, double guard_clearance,
                           const std::string& title, int panel_w = 460, int panel_h = 290);
// Rows top (X-Y) / front (X-Z) paths, one column per run.
Image renderPathGrid(const std::vector<const sim::Trace*>& runs, const std::string& title, int panel_w = 460,
                     int panel_h = 330);

// `count` instants (evenly spaced, the closest approach among them) of both arms: meshes
// when `bodies` is given, the control spheres faint, the pair of the smallest sphere gap
// highlighted and joined by a line, the end-effector trails so far. Rows: top and front.
Image renderSnapshotStrip(const sim::Trace& trace, const config::ControlModel& model, const RobotBodies* bodies,
                          int count = 5, int panel_px = 280);

// Histogram of direction reversals per run (sim::runReversals: the most of either arm), one
// bar per controller in each bin, for a batch of runs (`controllers` in display order).
Image renderReversalHistogram(const std::vector<sim::RunMetrics>& runs, const std::vector<std::string>& controllers,
                              int width = 1100);

}  // namespace sg::report

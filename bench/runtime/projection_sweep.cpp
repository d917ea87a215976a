// The bounded projection drawn: the planned speed ‖v_o‖ of the left arm swept from 0 to
// 0.3 m/s in 1000 steps at a fixed repulsion (the synthetic two-arm robot, a posture whose
// closest pair is inside the repulsion zone, the plan heading toward the other arm), for the
// guarded and the paper modes (the guarded repulsion's approach cap off, so that the
// repulsion stays fixed). Three panels: the command's repulsion along the pair normal
// at the control point against what the at-rest fallback gives, the projection scale s
// against the paper's unbounded formula, and the size of the joint command.
//   projection_sweep [OUT.png]     (default docs/projection_sweep.png)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sphereguard/report/canvas.h"
#include "sphereguard/report/plot.h"
#include "sphereguard/runtime/controller.h"
#include "sphereguard/runtime/formulas.h"
#include "runtime/test_models.h"

namespace {

using namespace sg;

struct SweepSeries {
  std::vector<double> speed, normal, at_rest, s, raw_s, qdot;
  double largest_raw_s = 0;
};

Eigen::VectorXd dampedSolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& y, double lambda) {
  Eigen::MatrixXd gram = jacobian * jacobian.transpose();
  gram.diagonal().array() += lambda * lambda;
  return jacobian.transpose() * gram.ldlt().solve(y);
}

SweepSeries sweep(config::ControllerMode mode, const Eigen::Vector3d& direction) {
  // The sweep is about the projection at a fixed repulsion: in guarded mode the repulsion would
  // answer the plans' approach, which grows with the swept speed, so that cap is turned off.
  runtime::RuntimeOptions options;
  options.approach_share = 0;  // the sigmoid alone
  const runtime::ControllerModel model(test::makeTwoArmModel(10, mode), options);
  const test::RepulsingPosture posture = test::findRepulsingPosture(model, 5);
  runtime::Controller controller(model);
  runtime::Input input = controller.makeInput();
  runtime::Output output = controller.makeOutput();
  input.arms[runtime::kLeft].q = posture.q[0];
  input.arms[runtime::kRight].q = posture.q[1];
  const runtime::ModelArm& left = model.arm(runtime::kLeft);
  kin::ChainPose pose(left.chain.dof());
  left.chain.forward(posture.q[0], pose);
  Eigen::MatrixXd tip(6, left.chain.dof());
  left.chain.tipJacobian(pose, tip);
  const int frame = left.spheres[static_cast<size_t>(posture.pair.sphere_a)].frame;
  Eigen::MatrixXd partial(3, frame);
  const Eigen::Vector3d center = test::sphereCenter(left, posture.q[0], posture.pair.sphere_a);
  left.chain.pointJacobian(pose, frame, center, partial);
  Eigen::MatrixXd point = Eigen::MatrixXd::Zero(3, left.chain.dof());
  point.leftCols(frame) = partial;
  const Eigen::Vector3d u =
      (center - test::sphereCenter(model.arm(runtime::kRight), posture.q[1], posture.pair.sphere_b)).normalized();
  SweepSeries series;
  for (int step = 0; step <= 1000; ++step) {
    const double speed = 0.3 * step / 1000.0;
    runtime::Twist plan;
    plan.head<3>() = speed * direction.normalized();
    plan.tail<3>() = Eigen::Vector3d(0.3, -0.2, 0.4);
    input.arms[runtime::kLeft].twist = plan;
    input.arms[runtime::kRight].twist.setZero();
    controller.reset();
    controller.update(input, output);
    const Eigen::VectorXd qdot = output.qdot[runtime::kLeft];
    const Eigen::VectorXd repulsion = controller.workspace().arms[runtime::kLeft].qdot_repulsion;
    const Eigen::VectorXd plan_only = dampedSolve(tip, plan, model.parameters().damping);
    series.speed.push_back(speed);
    series.normal.push_back(u.dot(point * (qdot - plan_only)));
    series.at_rest.push_back(u.dot(point * repulsion));
    series.s.push_back(output.diagnostics.arms[runtime::kLeft].s);
    const double raw = speed > 0 ? runtime::projectionScale(tip.topRows<3>() * repulsion, plan.head<3>()) : NAN;
    series.raw_s.push_back(std::clamp(raw, -20.0, 20.0));
    if (speed > 0) series.largest_raw_s = std::max(series.largest_raw_s, std::abs(raw));
    series.qdot.push_back(qdot.norm());
  }
  return series;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "docs/projection_sweep.png";
  const Eigen::Vector3d toward(0, -1, 0.2);
  const SweepSeries guarded = sweep(config::ControllerMode::Guarded, toward);
  const SweepSeries paper = sweep(config::ControllerMode::Paper, toward);
  const report::Color blue{31, 119, 180}, orange{255, 127, 14}, gray{120, 120, 120};

  report::LinePlot normal;
  normal.title = "Repulsion along the pair normal at the left control point (plan toward the other arm)";
  normal.x_label = "planned speed |v_o| [m/s]";
  normal.y_label = "m/s";
  normal.series.push_back({"guarded: command's repulsive part", guarded.speed, guarded.normal, blue, 2});
  normal.series.push_back({"paper: command's repulsive part", paper.speed, paper.normal, orange, 2});
  normal.thresholds.push_back({guarded.at_rest.front(), "at-rest fallback", gray});
  normal.y_include_zero = true;

  report::LinePlot scale;
  scale.title = "Projection scale s (|s| <= 5; angular part clamp(s, -1, 1))";
  scale.x_label = "planned speed |v_o| [m/s]";
  scale.y_label = "s";
  scale.series.push_back({"guarded: bounded s", guarded.speed, guarded.s, blue, 2});
  scale.series.push_back({"paper: bounded s", paper.speed, paper.s, orange, 2, report::LineStyle::Dashed});
  scale.series.push_back({"paper's 1 + x_rep.v_o/|v_o|^2 (clipped to +-20)", paper.speed, paper.raw_s, gray, 1});
  scale.y_range = std::make_pair(-20.0, 20.0);

  report::LinePlot size;
  size.title = "Size of the left arm's joint command: continuous from rest up";
  size.x_label = "planned speed |v_o| [m/s]";
  size.y_label = "|qdot| [rad/s]";
  size.series.push_back({"guarded", guarded.speed, guarded.qdot, blue, 2});
  size.series.push_back({"paper", paper.speed, paper.qdot, orange, 2});
  size.y_include_zero = true;

  const int width = 1000, height = 330;
  report::Image figure(width, 3 * height, report::Color{255, 255, 255});
  report::paste(figure, report::renderLinePlot(normal, width, height), 0, 0);
  report::paste(figure, report::renderLinePlot(scale, width, height), 0, height);
  report::paste(figure, report::renderLinePlot(size, width, height), 0, 2 * height);
  report::writePng(out, figure);
  double largest_step = 0;
  for (size_t i = 1; i < guarded.qdot.size(); ++i)
    largest_step = std::max(largest_step, std::abs(guarded.qdot[i] - guarded.qdot[i - 1]));
  std::printf("projection sweep: 1001 speeds 0..0.3 m/s; at rest the normal repulsion is %.4f m/s; guarded stays >= it "
              "(min %.4f), paper drops to %.4f; guarded |s| <= %.2f, the paper formula reaches %.3g; largest step of "
              "|qdot| %.5f rad/s; figure %s\n",
              guarded.at_rest.front(), *std::min_element(guarded.normal.begin(), guarded.normal.end()),
              *std::min_element(paper.normal.begin(), paper.normal.end()),
              std::max(std::abs(*std::min_element(guarded.s.begin(), guarded.s.end())),
                       *std::max_element(guarded.s.begin(), guarded.s.end())),
              paper.largest_raw_s, largest_step, out.c_str());
  return 0;
}

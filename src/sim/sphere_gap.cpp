#include "sphereguard/sim/sphere_gap.h"

#include <algorithm>
#include <cstdlib>

namespace sg::sim {

SphereGapEvaluator::SphereGapEvaluator(const config::ControlModel& model) : model_(&model) {
  for (const auto& pair : model.ignored_pairs) {
    ignored_.insert({pair.link_a, pair.link_b});
    ignored_.insert({pair.link_b, pair.link_a});
  }
}

SphereGap SphereGapEvaluator::evaluate(const kin::ChainPose& arm0, const kin::ChainPose& arm1) const {
  if (config::isPaddedOneArm(*model_)) return evaluateOneArm(arm0);
  SphereGap out;
  const auto& a = model_->arms[0].spheres;
  const auto& b = model_->arms[1].spheres;
  for (size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector3d pi = arm0.frames[static_cast<size_t>(a[i].frame)] * a[i].center;
    for (size_t j = 0; j < b.size(); ++j) {
      const Eigen::Vector3d pj = arm1.frames[static_cast<size_t>(b[j].frame)] * b[j].center;
      const double gap = (pi - pj).norm() - a[i].radius - b[j].radius;
      if (gap < out.gap) {
        out.gap = gap;
        out.sphere_a = static_cast<int>(i);
        out.sphere_b = static_cast<int>(j);
      }
      const double margins = a[i].margin + b[j].margin;
      if (margins > 0 && !ignored_.count({a[i].link, b[j].link})) out.beta_min = std::min(out.beta_min, gap / margins);
    }
  }
  return out;
}

SphereGap SphereGapEvaluator::evaluateOneArm(const kin::ChainPose& pose) const {
  SphereGap out;
  const auto& spheres = model_->arms[0].spheres;
  const bool body_pairs = model_->controller.bodyPairsOn(1);
  const bool intra_pairs = model_->controller.intra_arm_pairs;
  auto offer = [&](double gap, double margins, int a, int b, bool compared) {
    if (gap < out.gap) {
      out.gap = gap;
      out.sphere_a = a;
      out.sphere_b = b;
    }
    if (compared && margins > 0) out.beta_min = std::min(out.beta_min, gap / margins);
  };
  for (size_t i = 0; i < spheres.size(); ++i) {
    const auto& s = spheres[i];
    const Eigen::Vector3d p = pose.frames[static_cast<size_t>(s.frame)] * s.center;
    for (size_t j = 0; j < model_->body.size(); ++j) {
      const auto& b = model_->body[j];
      if (ignored_.count({s.link, b.link})) continue;
      offer((p - b.center).norm() - s.radius - b.radius, s.margin + b.margin, static_cast<int>(i),
            -1 - static_cast<int>(j), body_pairs && s.frame > 0);
    }
    // Within the arm, as the runtime compares them: links at least two joints apart.
    for (size_t j = i + 1; j < spheres.size(); ++j) {
      const auto& t = spheres[j];
      if (std::abs(s.frame - t.frame) < 2 || s.link == t.link || ignored_.count({s.link, t.link})) continue;
      const Eigen::Vector3d q = pose.frames[static_cast<size_t>(t.frame)] * t.center;
      offer((p - q).norm() - s.radius - t.radius, s.margin + t.margin, static_cast<int>(i), static_cast<int>(j),
            intra_pairs);
    }
  }
  return out;
}

double SphereGapEvaluator::bodyGap(int arm, const kin::ChainPose& pose) const {
  double gap = std::numeric_limits<double>::infinity();
  for (const auto& s : model_->arms[static_cast<size_t>(arm)].spheres) {
    const Eigen::Vector3d p = pose.frames[static_cast<size_t>(s.frame)] * s.center;
    for (const auto& b : model_->body)
      if (!ignored_.count({s.link, b.link})) gap = std::min(gap, (p - b.center).norm() - s.radius - b.radius);
  }
  return gap;
}

}  // namespace sg::sim

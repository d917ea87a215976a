#include "sphereguard/runtime/segment_distance.h"

#include <algorithm>

namespace sg::runtime {
namespace {

// Below this squared length a segment is treated as its start point.
constexpr double kDegenerate2 = 1e-24;

}  // namespace

double pointSegmentDistance2(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > kDegenerate2 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

// The closest points s ∈ [0, 1] on p and t ∈ [0, 1] on q minimise ‖p0 + s·d1 − q0 − t·d2‖²:
// the unconstrained minimum clamped to the square, one parameter at a time (each clamp is
// followed by the other parameter's exact minimum for it), as in Ericson's Real-Time
// Collision Detection, 5.1.9.
double segmentSegmentDistance2(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                               const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0;
  const Eigen::Vector3d d2 = q1 - q0;
  const Eigen::Vector3d r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= kDegenerate2 && e <= kDegenerate2) return r.squaredNorm();
  if (a <= kDegenerate2) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kDegenerate2) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denominator = a * e - b * b;  // ≥ 0; 0 when parallel
      s = denominator > kDegenerate2 * (a * e) ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - q0 - t * d2).squaredNorm();
}

}  // namespace sg::runtime

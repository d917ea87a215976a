#pragma once
// Distances between points and line segments: the broad phase bounds each sphere group by a
// capsule (a segment and a radius), which fits a link's row of spheres far tighter than one
// bounding sphere does.
#include <Eigen/Core>

namespace sg::runtime {

// Squared distance from point p to the segment [a, b] (a point when a = b).
double pointSegmentDistance2(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Squared distance between the segments [p0, p1] and [q0, q1] (either may be a point).
double segmentSegmentDistance2(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                               const Eigen::Vector3d& q1);

}  // namespace sg::runtime

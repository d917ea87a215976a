#include "sphereguard/fit/congruence.h"

#include <Eigen/SVD>

namespace sg::fit {

std::optional<Eigen::Isometry3d> congruentTransform(const geometry::TriangleMesh& from, const geometry::TriangleMesh& to,
                                                    double tolerance) {
  const size_t n = from.vertices.size();
  if (n < 3 || n != to.vertices.size() || from.triangles.size() != to.triangles.size()) return std::nullopt;
  for (size_t t = 0; t < from.triangles.size(); ++t)
    if (from.triangles[t] != to.triangles[t]) return std::nullopt;
  // Kabsch: the rotation that best maps the centred `from` onto the centred `to`.
  Eigen::Vector3d from_mean = Eigen::Vector3d::Zero(), to_mean = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    from_mean += from.vertices[i];
    to_mean += to.vertices[i];
  }
  from_mean /= static_cast<double>(n);
  to_mean /= static_cast<double>(n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i) covariance += (to.vertices[i] - to_mean) * (from.vertices[i] - from_mean).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) flip(2, 2) = -1;  // a rotation, not a mirror
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = svd.matrixU() * flip * svd.matrixV().transpose();
  transform.translation() = to_mean - transform.linear() * from_mean;
  for (size_t i = 0; i < n; ++i)
    if ((transform * from.vertices[i] - to.vertices[i]).norm() > tolerance) return std::nullopt;
  return transform;
}

}  // namespace sg::fit

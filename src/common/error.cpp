#include "sphereguard/common/error.h"

#include <array>
#include <utility>

namespace sg {
namespace {
constexpr std::array<std::pair<ErrorKind, std::string_view>, 12> kKinds{{
    {ErrorKind::Usage, "usage"},
    {ErrorKind::Urdf, "urdf"},
    {ErrorKind::Mesh, "mesh"},
    {ErrorKind::Geometry, "geometry"},
    {ErrorKind::Arm, "arm"},
    {ErrorKind::RobotConfig, "robot-config"},
    {ErrorKind::ControlYaml, "control-yaml"},
    {ErrorKind::HashMismatch, "hash-mismatch"},
    {ErrorKind::Io, "io"},
    {ErrorKind::Fit, "fit"},
    {ErrorKind::Validation, "validation"},
    {ErrorKind::Internal, "internal"},
}};
}  // namespace

std::string_view errorKindName(ErrorKind kind) {
  for (const auto& [k, name] : kKinds)
    if (k == kind) return name;
  return "internal";
}

std::span<const ErrorKind> allErrorKinds() {
  static const auto kinds = [] {
    std::array<ErrorKind, kKinds.size()> list{};
    for (size_t i = 0; i < kKinds.size(); ++i) list[i] = kKinds[i].first;
    return list;
  }();
  return kinds;
}

Error::Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}

Error::Error(ErrorKind kind, const std::string& file, const std::string& element, const std::string& what)
    : std::runtime_error(file + (element.empty() ? "" : ": " + element) + ": " + what), kind_(kind) {}

}  // namespace sg

// libFuzzer target: the control-point YAML reader (config::parseControlYaml), and for a
// file it accepts, the runtime model built from it and one controller tick, which must
// give a finite command. Rejections are sg::Error and are fine; anything else (a crash, an
// uncaught exception, a sanitizer report, a NaN command) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sphereguard/common/error.h"
#include "sphereguard/config/control_yaml.h"
#include "sphereguard/runtime/controller.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sg::config::ControlModel model;
  try {
    model = sg::config::parseControlYaml(text, "fuzz.yaml");
  } catch (const sg::Error&) {
    return 0;
  }
  if (model.arms.size() != 2) return 0;
  try {
    sg::runtime::Controller controller{sg::runtime::ControllerModel(model)};
    sg::runtime::Input input = controller.makeInput();
    for (int a = 0; a < sg::runtime::kArmCount; ++a) {
      const auto& arm = controller.model().arm(a);
      auto& q = input.arms[static_cast<size_t>(a)].q;
      for (Eigen::Index k = 0; k < q.size(); ++k) {
        // Mid-range where the range is finite (continuous joints: 0).
        const double mid = 0.5 * (arm.lower[k] + arm.upper[k]);
        q[k] = std::isfinite(mid) ? mid : 0.0;
      }
      input.arms[static_cast<size_t>(a)].twist << 0.1, 0.0, 0.0, 0.0, 0.0, 0.0;
    }
    sg::runtime::Output output = controller.makeOutput();
    controller.update(input, output);
    for (const auto& qdot : output.qdot)
      if (!qdot.allFinite()) __builtin_trap();
  } catch (const sg::Error&) {
    return 0;  // a model the runtime refuses (e.g. two spheres with zero margins)
  }
  return 0;
}

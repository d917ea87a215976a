#include "sphereguard/sim/sim_controller.h"

#include "sphereguard/common/error.h"
#include "sphereguard/sim/baseline_controllers.h"
#include "sphereguard/sim/runtime_controller.h"

namespace sg::sim {

const char* controllerKindName(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::None: return "none";
    case ControllerKind::Paper: return "paper";
    case ControllerKind::Guarded: return "guarded";
    case ControllerKind::Apf: return "apf";
  }
  return "none";
}

ControllerKind parseControllerKind(const std::string& name) {
  for (ControllerKind kind : kAllControllers)
    if (name == controllerKindName(kind)) return kind;
  throw Error(ErrorKind::Usage, "--controller", name, "expected none, paper, guarded or apf");
}

std::unique_ptr<SimController> makeController(ControllerKind kind, const config::ControlModel& model,
                                              const ApfParameters& apf) {
  switch (kind) {
    case ControllerKind::None: return std::make_unique<NominalController>(model.controller.damping);
    case ControllerKind::Paper: return std::make_unique<RuntimeController>(model, config::ControllerMode::Paper);
    case ControllerKind::Guarded: return std::make_unique<RuntimeController>(model, config::ControllerMode::Guarded);
    case ControllerKind::Apf: return std::make_unique<PotentialFieldController>(model, apf);
  }
  throw Error(ErrorKind::Internal, "unknown controller kind");
}

}  // namespace sg::sim

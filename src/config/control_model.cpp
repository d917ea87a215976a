#include "config/control_model.h"

namespace sg::config {

const char* controllerModeName(ControllerMode mode) {
  switch (mode) {
    case ControllerMode::Paper: return "paper";
    case ControllerMode::Guarded: return "guarded";
  }
  return "guarded";
}

const char* yieldRuleName(YieldRule rule) {
  switch (rule) {
    case YieldRule::Priority: return "priority";
    case YieldRule::NearerTarget: return "nearer_target";
    case YieldRule::FreesSooner: return "frees_sooner";
  }
  return "frees_sooner";
}

}  // namespace sg::config

#include "config/control_model.h"

namespace sg::config {

const char* controllerModeName(ControllerMode mode) {
  switch (mode) {
    case ControllerMode::Paper: return "paper";
    case ControllerMode::Guarded: return "guarded";
  }
  return "guarded";
}

}  // namespace sg::config

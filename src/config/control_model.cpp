#include "sphereguard/config/control_model.h"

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

ArmModel placeholderArm() {
  ArmModel arm;
  arm.name = kPlaceholderArmName;
  return arm;
}

bool isPlaceholderArm(const ArmModel& arm) { return arm.chain.dof() == 0 && arm.spheres.empty(); }

void padToTwoArms(ControlModel& model) {
  if (model.arms.size() == 1) model.arms.push_back(placeholderArm());
}

void dropPlaceholderArms(ControlModel& model) { std::erase_if(model.arms, isPlaceholderArm); }

bool isPaddedOneArm(const ControlModel& model) { return model.arms.size() == 2 && isPlaceholderArm(model.arms[1]); }

}  // namespace sg::config

// Kept apart from controller_model.cpp so that programs building their model in code do
// not pull the YAML reader into their link.
#include "sphereguard/config/control_yaml.h"
#include "sphereguard/runtime/controller_model.h"

namespace sg::runtime {

ControllerModel ControllerModel::fromYaml(const std::filesystem::path& path, RuntimeOptions options) {
  return ControllerModel(config::readControlYaml(path), options, path.string());
}

}  // namespace sg::runtime

#pragma once
// The options by which sim, validate, audit and tune find their robot: --spheres, then
// --urdf, --config and --package-dir, which default to what the spheres file records.
#include "sphereguard/sim/sim_setup.h"

namespace CLI {
class App;
}

namespace sg::cli {

// `config_use` says what this command reads from the config ("home poses, targets").
void addSetupOptions(CLI::App* cmd, sim::SimSetupOptions& setup, const char* config_use, bool spheres_required);

// sim::loadSimSetup, saying its warnings.
sim::SimSetup loadSetup(const sim::SimSetupOptions& options);

}  // namespace sg::cli

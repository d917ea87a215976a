#pragma once
// The `sphereguard` command's exit codes: one per error kind, so that scripts can tell a
// broken URDF from a broken mesh or a stale control-point YAML. The numbers are the CLI's
// contract (README "Exit codes"); the libraries' errors carry only their kind.
#include <string>

#include "sphereguard/common/error.h"

namespace sg::cli {

int exitCodeOf(ErrorKind kind);

// The table of exit codes, for --help.
std::string exitCodeTable();

}  // namespace sg::cli

#include "sphereguard/cli/exit_codes.h"

namespace sg::cli {

int exitCodeOf(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Usage: return 2;
    case ErrorKind::Urdf: return 3;
    case ErrorKind::Mesh: return 4;
    case ErrorKind::Geometry: return 5;
    case ErrorKind::Arm: return 6;
    case ErrorKind::RobotConfig: return 7;
    case ErrorKind::ControlYaml: return 8;
    case ErrorKind::HashMismatch: return 9;
    case ErrorKind::Io: return 10;
    case ErrorKind::Fit: return 11;
    case ErrorKind::Validation: return 12;
    case ErrorKind::Internal: return 70;
  }
  return 70;
}

std::string exitCodeTable() {
  std::string table = "Exit codes:\n  0  success\n  1  unexpected failure\n";
  for (const ErrorKind kind : allErrorKinds()) {
    const std::string code = std::to_string(exitCodeOf(kind));
    table += "  " + code + std::string(code.size() < 2 ? 2 : 1, ' ') + std::string(errorKindName(kind)) + "\n";
  }
  return table;
}

}  // namespace sg::cli

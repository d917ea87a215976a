#pragma once
// The one error type every layer throws. Each kind has its own process exit code so that
// scripts can tell a broken URDF from a broken mesh or a stale control-point YAML.
#include <stdexcept>
#include <string>
#include <string_view>

namespace sg {

enum class ErrorKind : int {
  Usage = 2,          // bad command line
  Urdf = 3,           // URDF XML / tree problems (malformed, loops, two roots)
  Mesh = 4,           // a mesh file missing, unsupported, corrupt, NaN vertices
  Geometry = 5,       // a link with no usable geometry, zero volume
  Arm = 6,            // arm base/tip missing or not a serial chain
  RobotConfig = 7,    // configs/*.yaml: unknown keys, bad values
  ControlYaml = 8,    // control-point YAML: schema violations, wrong version
  HashMismatch = 9,   // control-point YAML written for another URDF / meshes
  Io = 10,            // cannot read or write a file
  Fit = 11,           // the fit could not meet its requirement
  Validation = 12,    // validate: the guarded controller let the meshes touch
  Internal = 70,      // a bug: please report
};

// Short lower-case name of the kind ("urdf", "mesh", ...), used in --help and messages.
std::string_view errorKindName(ErrorKind kind);

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message);
  // "FILE: ELEMENT: WHAT" — the one-line form every user-facing error takes.
  Error(ErrorKind kind, const std::string& file, const std::string& element, const std::string& what);

  ErrorKind kind() const { return kind_; }
  int exitCode() const { return static_cast<int>(kind_); }

 private:
  ErrorKind kind_;
};

// The table of exit codes, for --help and the README.
std::string exitCodeTable();

}  // namespace sg

#pragma once
/// @file
/// The one error type every layer throws, the runtime included.
///
/// An error's kind says which input was wrong, so that a caller can react to it: a robot
/// controller to a control-point file it cannot use (ControlYaml, Io), the tools to a broken
/// URDF, mesh or config. The kinds carry no numbers: the `sphereguard` command gives each
/// one its process exit code (src/cli/exit_codes.h), which is the CLI's contract, not the
/// library's.
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

/// sphereguard: sphere models of robots and dual-arm self-collision avoidance on them.
namespace sg {

/// What was wrong.
enum class ErrorKind {
  Usage,         ///< a bad argument (command line, or a value a caller passed)
  Urdf,          ///< URDF XML / tree problems (malformed, loops, two roots)
  Mesh,          ///< a mesh file missing, unsupported, corrupt, NaN vertices
  Geometry,      ///< a link with no usable geometry, zero volume
  Arm,           ///< arm base/tip missing or not a serial chain
  RobotConfig,   ///< configs/*.yaml: unknown keys, bad values
  ControlYaml,   ///< a control-point YAML or model: schema violations, wrong version, inconsistent model
  HashMismatch,  ///< a control-point YAML written for another URDF / meshes
  Io,            ///< a file that cannot be read or written
  Fit,           ///< the fit could not meet its requirement
  Validation,    ///< validate: the guarded controller let the meshes touch
  Internal,      ///< a bug: please report
};

/// Short lower-case name of the kind ("urdf", "mesh", ...), used in --help and messages.
std::string_view errorKindName(ErrorKind kind);

/// Every kind, in the order of the enumeration.
std::span<const ErrorKind> allErrorKinds();

/// An error with its kind; what() is one line.
class Error : public std::runtime_error {
 public:
  /// An error whose message is `message` as it is.
  Error(ErrorKind kind, const std::string& message);
  /// "FILE: ELEMENT: WHAT": the one-line form every user-facing error takes.
  Error(ErrorKind kind, const std::string& file, const std::string& element, const std::string& what);

  ErrorKind kind() const { return kind_; }  ///< what was wrong

 private:
  ErrorKind kind_;
};

}  // namespace sg

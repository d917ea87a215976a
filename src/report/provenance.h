#pragma once
// How a section of the report was made: the command, the build, the date, the inputs and
// their hashes, the arms, and the warnings of the run. Shown at the top of the page, so that
// a report that travels (attached to a ticket, copied to a wiki) says where it came from.
#include <string>
#include <vector>

namespace sg::report {

struct Provenance {
  std::string command_line;           // as typed
  std::string version;                // "sphereguard 0.1.0 (commit abc1234)"
  std::string date;                   // UTC, ISO 8601
  std::string seed;                   // "" when the run draws nothing
  std::string urdf, urdf_sha256;
  std::string spheres;                // the sphere or control-point file read ("" for fit)
  std::string config;                 // the robot config used ("" = none)
  std::vector<std::string> arms;      // "left: base → tip"
  bool arms_proposed = false;         // no config named them: fit proposed them from the URDF
  std::vector<std::string> warnings;  // convex-hull fallbacks, links without spheres, notes
  bool empty() const { return command_line.empty() && urdf.empty(); }
};

// A collapsible block "HEADING: how it was made" (empty when `provenance` is empty).
std::string provenanceHtml(const std::string& heading, const Provenance& provenance);

}  // namespace sg::report

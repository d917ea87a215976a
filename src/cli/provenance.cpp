#include "cli/provenance.h"

#include <chrono>
#include <ctime>

#include "common/error.h"
#include "common/sha256.h"

#ifndef SG_VERSION
#define SG_VERSION "unknown"
#endif
#ifndef SG_COMMIT
#define SG_COMMIT ""
#endif

namespace sg::cli {
namespace {

std::string& commandLine() {
  static std::string line;
  return line;
}

// A word as a shell would need it typed.
std::string shellWord(const std::string& word) {
  if (!word.empty() && word.find_first_of(" \t\"'\\$`*?;&|<>()[]{}") == std::string::npos) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void recordCommandLine(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i > 0 ? " " : "") + shellWord(argv[i]);
  commandLine() = line;
}

report::Provenance runProvenance() {
  report::Provenance p;
  p.command_line = commandLine();
  p.version = std::string("sphereguard ") + SG_VERSION;
  if (std::string(SG_COMMIT).size() > 0) p.version += std::string(" (configured from commit ") + SG_COMMIT + ")";
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  p.date = buffer;
  return p;
}

void addUrdf(report::Provenance& provenance, const std::filesystem::path& urdf) {
  if (urdf.empty()) return;
  provenance.urdf = std::filesystem::absolute(urdf).lexically_normal().string();
  try {
    provenance.urdf_sha256 = sha256HexOfFile(urdf);
  } catch (const Error&) {
    provenance.urdf_sha256.clear();
  }
}

std::vector<std::string> sphereSetWarnings(const fit::SphereSet& spheres) {
  std::vector<std::string> warnings;
  if (!spheres.note.empty()) warnings.push_back(spheres.note);
  for (const auto& link : spheres.links) {
    if (link.spheres.empty()) warnings.push_back(link.link + ": no spheres");
    if (!link.geometryClosed())
      warnings.push_back(link.link + ": open mesh; inside tests used its convex hull");
    if (!link.note.empty()) warnings.push_back(link.link + ": " + link.note);
  }
  return warnings;
}

}  // namespace sg::cli

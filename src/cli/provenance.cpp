#include "sphereguard/cli/provenance.h"

#include <chrono>
#include <ctime>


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

}  // namespace sg::cli

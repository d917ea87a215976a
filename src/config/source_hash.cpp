#include "sphereguard/config/source_hash.h"

#include <algorithm>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/common/sha256.h"

namespace sg::config {
namespace fs = std::filesystem;

namespace {

std::string relativeToFolder(const fs::path& file, const fs::path& folder) {
  const fs::path absolute_file = fs::absolute(file).lexically_normal();
  const fs::path absolute_folder = fs::absolute(folder).lexically_normal();
  fs::path relative = absolute_file.lexically_relative(absolute_folder);
  if (relative.empty()) relative = absolute_file;  // other root: keep it absolute
  return relative.generic_string();
}

std::string manifestHash(const std::vector<std::string>& relative_paths, const std::vector<fs::path>& files) {
  std::string manifest;
  for (size_t i = 0; i < files.size(); ++i) manifest += sha256HexOfFile(files[i]) + "  " + relative_paths[i] + "\n";
  return "sha256:" + sha256Hex(manifest);
}

}  // namespace

SourceFiles hashSourceFiles(const fs::path& urdf, const std::vector<fs::path>& other_files) {
  const fs::path folder = fs::absolute(urdf).parent_path();
  std::vector<std::pair<std::string, fs::path>> others;
  for (const auto& file : other_files) others.emplace_back(relativeToFolder(file, folder), file);
  std::sort(others.begin(), others.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  others.erase(std::unique(others.begin(), others.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
               others.end());

  SourceFiles result;
  std::vector<fs::path> files;
  result.relative_paths.push_back(urdf.filename().generic_string());
  files.push_back(urdf);
  for (const auto& [relative, file] : others) {
    if (relative == result.relative_paths.front()) continue;  // the URDF listed again
    result.relative_paths.push_back(relative);
    files.push_back(file);
  }
  result.hash = manifestHash(result.relative_paths, files);
  return result;
}

std::optional<std::string> checkSourceHash(const ControlDocument& model, const fs::path& urdf_override) {
  if (model.source_hash.empty() || model.source_files.empty())
    return "no source hash recorded: cannot tell whether the URDF or meshes changed";
  const fs::path urdf = urdf_override.empty() ? fs::path(model.urdf) : urdf_override;
  const fs::path folder = fs::absolute(urdf).parent_path();
  std::vector<fs::path> files{urdf};
  for (size_t i = 1; i < model.source_files.size(); ++i) {
    const fs::path recorded(model.source_files[i]);
    files.push_back(recorded.is_absolute() ? recorded : folder / recorded);
  }
  for (const auto& file : files)
    if (!fs::is_regular_file(file))
      return "source file " + file.string() + " is missing: cannot check the source hash " + model.source_hash;
  std::string now;
  try {
    now = manifestHash(model.source_files, files);
  } catch (const Error& e) {
    return std::string("cannot check the source hash: ") + e.what();
  }
  if (now == model.source_hash) return std::nullopt;
  return "source hash mismatch: the YAML was built from " + model.source_hash + " but " + urdf.string() +
         " and its meshes now hash to " + now + " (the robot changed since the fit: fit and export again)";
}

void requireSourceHash(const ControlDocument& model, const fs::path& urdf_override) {
  if (auto warning = checkSourceHash(model, urdf_override))
    throw Error(ErrorKind::HashMismatch, urdf_override.empty() ? model.urdf : urdf_override.string(), "source_hash",
                *warning);
}

}  // namespace sg::config

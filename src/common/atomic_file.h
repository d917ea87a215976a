#pragma once
// Every file sphereguard writes goes through here: the bytes go to a temporary file in the
// destination folder, are flushed to disk, and only then renamed over the destination, so
// an interrupted run leaves the previous output intact and never a half-written file.
#include <filesystem>
#include <string_view>

namespace sg {

// Writes `contents` to `path` atomically. Creates missing parent folders. Throws
// sg::Error(Io) naming the file on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

// Reads a whole file; throws sg::Error(Io) naming the file when it cannot.
std::string readFile(const std::filesystem::path& path);

}  // namespace sg

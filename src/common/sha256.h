#pragma once
// SHA-256 (FIPS 180-4), used to fingerprint the URDF and meshes a control-point YAML was
// built from, so a stale YAML is noticed. Small and dependency-free on purpose: the runtime
// library must not pull in a crypto library for one checksum.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace sg {

class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  // Finishes the digest; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> digest();
  std::string hexDigest();  // 64 lower-case hex digits

 private:
  void compressBlock(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

// Lower-case hex SHA-256 of `bytes`.
std::string sha256Hex(std::string_view bytes);
// Lower-case hex SHA-256 of a file's contents; throws sg::Error(Io) when it cannot be read.
std::string sha256HexOfFile(const std::filesystem::path& path);

}  // namespace sg

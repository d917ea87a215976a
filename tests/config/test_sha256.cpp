// SHA-256 against the FIPS 180-2 / NIST example vectors, plus padding-boundary lengths
// whose digests come from an independent implementation (coreutils sha256sum).
#include <gtest/gtest.h>

#include <string>

#include "sphereguard/common/sha256.h"
#include "support/test_support.h"
#include "sphereguard/common/atomic_file.h"

namespace {

TEST(Sha256, FipsVectors) {
  EXPECT_EQ(sg::sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sg::sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sg::sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sg::sha256Hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(sg::sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  const std::pair<size_t, const char*> cases[] = {
      {55, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"},
      {56, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"},
      {57, "f13b2d724659eb3bf47f2dd6af1accc87b81f09f59f2b75e5c0bed6589dfe8c6"},
      {63, "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34"},
      {64, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"},
      {65, "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0"},
      {119, "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb"},
      {120, "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c"},
  };
  for (const auto& [length, digest] : cases) EXPECT_EQ(sg::sha256Hex(std::string(length, 'a')), digest) << length;
}

TEST(Sha256, IncrementalUpdatesInOddChunksMatchOneShot) {
  std::string message;
  for (int i = 0; i < 1000; ++i) message.push_back(static_cast<char>((i * 37 + 11) % 256));
  const std::string one_shot = sg::sha256Hex(message);
  for (size_t chunk : {1u, 3u, 63u, 64u, 65u, 200u}) {
    sg::Sha256 hasher;
    for (size_t pos = 0; pos < message.size(); pos += chunk) hasher.update(std::string_view(message).substr(pos, chunk));
    EXPECT_EQ(hasher.hexDigest(), one_shot) << "chunk " << chunk;
  }
}

TEST(Sha256, FileDigestEqualsTextDigest) {
  sg::test::TempDir dir;
  sg::writeFileAtomically(dir.path() / "f.bin", "abc");
  EXPECT_EQ(sg::sha256HexOfFile(dir.path() / "f.bin"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

}  // namespace

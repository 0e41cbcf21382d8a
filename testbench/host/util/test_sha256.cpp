// SPDX-License-Identifier: Apache-2.0
// SHA-256 against the FIPS 180-2/4 example vectors and padding-boundary lengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "host/util/error.h"
#include "host/util/sha256.h"

namespace {

std::vector<std::uint8_t> bytes_of(const std::string& s) {
  return {s.begin(), s.end()};
}

TEST(Sha256, EmptyMessage) {
  EXPECT_EQ(ldc::sha256_hex(std::vector<std::uint8_t>{}),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, Abc) {
  EXPECT_EQ(ldc::sha256_hex(bytes_of("abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(ldc::sha256_hex_string("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, FipsTwoBlockMessage448Bits) {
  EXPECT_EQ(ldc::sha256_hex(bytes_of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, FipsMessage896Bits) {
  EXPECT_EQ(ldc::sha256_hex(bytes_of(
                "abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopq"
                "klmnopqrlmnopqrsmnopqrstnopqrstu")),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

TEST(Sha256, OneMillionA) {
  EXPECT_EQ(ldc::sha256_hex(std::vector<std::uint8_t>(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, OneMillionAFedInOddChunks) {
  ldc::Sha256 h;
  const std::vector<std::uint8_t> chunk(997, 'a');
  std::size_t left = 1000000;
  while (left > 0) {
    const std::size_t n = std::min(left, chunk.size());
    h.update(chunk.data(), n);
    left -= n;
  }
  const auto d = h.digest();
  EXPECT_EQ(ldc::to_hex(d.data(), d.size()),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Lengths around the 55/56-byte padding boundary and the 64-byte block boundary (expected
// values from coreutils sha256sum).
TEST(Sha256, PaddingBoundaries) {
  const struct {
    std::size_t length;
    const char* hex;
  } cases[] = {
      {55, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"},
      {63, "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34"},
      {64, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"},
      {65, "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0"},
      {119, "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb"},
      {120, "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(ldc::sha256_hex(std::vector<std::uint8_t>(c.length, 'a')), c.hex)
        << "length " << c.length;
  }
  EXPECT_EQ(ldc::sha256_hex(std::vector<std::uint8_t>{0x00}),
            "6e340b9cffb37a989ca544e6bb780a2c78901d3fb33738768511a30617afa01d");
}

TEST(Sha256, ByteAtATimeMatchesOneShot) {
  const std::string msg = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  ldc::Sha256 h;
  for (char c : msg) {
    const auto b = static_cast<std::uint8_t>(c);
    h.update(&b, 1);
  }
  const auto d = h.digest();
  EXPECT_EQ(ldc::to_hex(d.data(), d.size()),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, UseAfterDigestThrows) {
  ldc::Sha256 h;
  h.digest();
  const std::uint8_t b = 0;
  EXPECT_THROW(h.update(&b, 1), ldc::Error);
  EXPECT_THROW(h.digest(), ldc::Error);
}

TEST(Sha256, File) {
  const std::string path = std::string(LDC_BINARY_DIR) + "/test_sha256_abc.txt";
  {
    std::ofstream out(path, std::ios::binary);
    out << "abc";
  }
  EXPECT_EQ(ldc::sha256_hex_file(path),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  std::remove(path.c_str());
}

TEST(Sha256, MissingFileThrowsNamingIt) {
  const std::string path = std::string(LDC_BINARY_DIR) + "/no_such_file_for_sha256";
  try {
    ldc::sha256_hex_file(path);
    FAIL() << "expected ldc::Error";
  } catch (const ldc::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace

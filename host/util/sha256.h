// SPDX-License-Identifier: Apache-2.0
// SHA-256 (FIPS 180-4) through OpenSSL's EVP interface, for vector manifests and file checks.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ldc {

/// Incremental SHA-256. update() any number of times, then digest() once. Move-only (it owns
/// an OpenSSL EVP_MD_CTX).
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(Sha256&& other) noexcept;
  Sha256& operator=(Sha256&& other) noexcept;
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const std::uint8_t* data, std::size_t size);
  void update(const std::vector<std::uint8_t>& bytes) { update(bytes.data(), bytes.size()); }
  /// Finishes the hash; the object must not be updated afterwards (ldc::Error if it is).
  std::array<std::uint8_t, 32> digest();

 private:
  void* ctx_ = nullptr;  ///< EVP_MD_CTX*, kept opaque so OpenSSL's headers stay out of ours
  bool finished_ = false;
};

/// Lower-case 64-digit hex digest.
std::string sha256_hex(const std::vector<std::uint8_t>& bytes);
std::string sha256_hex_string(const std::string& text);
/// Digest of a whole file, read in chunks; ldc::Error naming the file if it cannot be read.
std::string sha256_hex_file(const std::string& path);
/// Lower-case hex of any byte array.
std::string to_hex(const std::uint8_t* data, std::size_t size);

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
#include "host/util/sha256.h"

#include <openssl/evp.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "host/util/error.h"

namespace ldc {

namespace {
EVP_MD_CTX* ctx_of(void* p) {
  return static_cast<EVP_MD_CTX*>(p);
}
}  // namespace

Sha256::Sha256() : ctx_(EVP_MD_CTX_new()) {
  if (ctx_ == nullptr || EVP_DigestInit_ex(ctx_of(ctx_), EVP_sha256(), nullptr) != 1)
    throw Error("SHA-256: OpenSSL could not initialise a digest context");
}

Sha256::~Sha256() {
  EVP_MD_CTX_free(ctx_of(ctx_));
}

Sha256::Sha256(Sha256&& other) noexcept : ctx_(other.ctx_), finished_(other.finished_) {
  other.ctx_ = nullptr;
}

Sha256& Sha256::operator=(Sha256&& other) noexcept {
  if (this != &other) {
    EVP_MD_CTX_free(ctx_of(ctx_));
    ctx_ = other.ctx_;
    finished_ = other.finished_;
    other.ctx_ = nullptr;
  }
  return *this;
}

void Sha256::update(const std::uint8_t* data, std::size_t size) {
  if (finished_ || ctx_ == nullptr) throw Error("SHA-256: update after digest");
  if (size == 0) return;
  if (EVP_DigestUpdate(ctx_of(ctx_), data, size) != 1)
    throw Error("SHA-256: OpenSSL update failed");
}

std::array<std::uint8_t, 32> Sha256::digest() {
  if (finished_ || ctx_ == nullptr) throw Error("SHA-256: digest taken twice");
  std::array<std::uint8_t, 32> out{};
  unsigned int n = 0;
  if (EVP_DigestFinal_ex(ctx_of(ctx_), out.data(), &n) != 1 || n != out.size())
    throw Error("SHA-256: OpenSSL final failed");
  finished_ = true;
  return out;
}

std::string to_hex(const std::uint8_t* data, std::size_t size) {
  static const char kDigits[] = "0123456789abcdef";
  std::string s;
  s.reserve(2 * size);
  for (std::size_t i = 0; i < size; ++i) {
    s.push_back(kDigits[data[i] >> 4]);
    s.push_back(kDigits[data[i] & 0x0f]);
  }
  return s;
}

std::string sha256_hex(const std::vector<std::uint8_t>& bytes) {
  Sha256 h;
  h.update(bytes);
  const auto d = h.digest();
  return to_hex(d.data(), d.size());
}

std::string sha256_hex_string(const std::string& text) {
  Sha256 h;
  h.update(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  const auto d = h.digest();
  return to_hex(d.data(), d.size());
}

std::string sha256_hex_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for hashing: " + std::strerror(errno));
  Sha256 h;
  std::vector<char> chunk(1 << 16);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const std::streamsize got = in.gcount();
    if (got > 0) {
      h.update(reinterpret_cast<const std::uint8_t*>(chunk.data()), static_cast<std::size_t>(got));
    }
  }
  if (in.bad()) throw Error(path + ": read error while hashing");
  const auto d = h.digest();
  return to_hex(d.data(), d.size());
}

}  // namespace ldc

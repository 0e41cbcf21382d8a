// SPDX-License-Identifier: Apache-2.0
// Atomic (temporary + rename) output and checked whole-file input.
#include "host/util/file_util.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "host/util/error.h"

namespace ldc {
namespace fs = std::filesystem;

void atomic_write(const std::string& path, const std::function<void(const std::string&)>& write) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // Unique per process so two writers of the same file never share a temporary.
  const std::string tmp_name = "." + target.stem().string() + ".tmp" +
                               std::to_string(static_cast<long>(::getpid())) +
                               target.extension().string();
  const fs::path tmp = dir / tmp_name;
  try {
    write(tmp.string());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot write (rename failed: " + ec.message() + ")", Error::kOutput);
  }
}

void atomic_write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  atomic_write(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f)
      throw Error(path + ": cannot open for writing: " + std::strerror(errno), Error::kOutput);
    f.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
    f.flush();
    if (!f) throw Error(path + ": write failed", Error::kOutput);
  });
}

void atomic_write_text(const std::string& path, const std::string& text) {
  atomic_write_bytes(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

std::vector<std::uint8_t> read_file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path + ": cannot open: " + std::strerror(errno), Error::kInput);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                  std::istreambuf_iterator<char>());
  if (f.bad()) throw Error(path + ": read failed", Error::kInput);
  return bytes;
}

std::string read_file_text(const std::string& path) {
  const auto bytes = read_file_bytes(path);
  return std::string(bytes.begin(), bytes.end());
}

void make_directories(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw Error(path + ": cannot create directory: " + ec.message(), Error::kOutput);
}

}  // namespace ldc

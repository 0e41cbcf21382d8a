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
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw Error(path + ": is a directory (a file was expected)", Error::kInput);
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

namespace {
fs::path parent_of(const std::string& path) {
  const fs::path p = fs::path(path).lexically_normal();
  fs::path dir = p.has_filename() ? p.parent_path() : p.parent_path().parent_path();
  return dir.empty() ? fs::path(".") : dir;
}
}  // namespace

void check_output_file(const std::string& path) {
  if (path.empty()) throw Error("empty output file name", Error::kOutput);
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw Error(path + ": is a directory (an output file was expected)", Error::kOutput);
  const fs::path dir = parent_of(path);
  if (!fs::exists(dir, ec))
    throw Error(path + ": output directory " + dir.string() +
                    " does not exist (ldc creates no parent directories)",
                Error::kOutput);
  if (!fs::is_directory(dir, ec))
    throw Error(path + ": " + dir.string() + " is not a directory", Error::kOutput);
}

void check_output_dir(const std::string& path) {
  if (path.empty()) throw Error("empty output directory name", Error::kOutput);
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec))
      throw Error(path + ": exists and is not a directory (an output directory was expected)",
                  Error::kOutput);
    return;
  }
  const fs::path dir = parent_of(path);
  if (!fs::is_directory(dir, ec))
    throw Error(path + ": parent directory " + dir.string() +
                    " does not exist (ldc creates only the last level of an output directory)",
                Error::kOutput);
}

void make_directories(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw Error(path + ": cannot create directory: " + ec.message(), Error::kOutput);
}

}  // namespace ldc

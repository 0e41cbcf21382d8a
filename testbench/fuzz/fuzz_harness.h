// SPDX-License-Identifier: Apache-2.0
// The parser fuzz harnesses (one per reader): the registry and the helpers they share, used by
// the libFuzzer binaries and by the corpus replay test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "host/util/error.h"

namespace ldc::fuzz {

/// One harness: feeds `size` bytes to a reader. A reader may refuse the input only with
/// ldc::Error whose message names the file it read; anything else (another exception type, a
/// message without the file name, a sanitizer report) aborts the process as a finding.
using Harness = void (*)(const std::uint8_t* data, std::size_t size);

struct Target {
  const char* name;  ///< also the corpus folder testbench/fuzz/corpus/<name>
  Harness run;
  const char* what;  ///< the reader it drives
};

/// Every harness linked into this binary (each family's object file registers its own).
std::vector<Target>& targets();

/// The harness called `name`, or nullptr.
const Target* find_target(const std::string& name);

/// Registers harnesses at static initialization (the families are OBJECT libraries, so their
/// registrations are always linked).
struct Registrar {
  explicit Registrar(std::initializer_list<Target> list) {
    for (const Target& t : list) targets().push_back(t);
  }
};

/// Reports a finding on stderr and aborts (libFuzzer saves the input).
[[noreturn]] void finding(const std::string& what);

/// A private scratch folder (in RAM when /dev/shm exists).
const std::filesystem::path& scratch();

/// Empties the scratch folder and returns scratch()/name.
std::filesystem::path fresh_file(const std::string& name);

void write_bytes(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size);

/// Runs `read`; a refusal is fine only as an ldc::Error whose message names `file` (if given).
template <typename Read>
void expect_clean(const std::string& file, Read read) {
  try {
    read();
  } catch (const Error& e) {
    const std::string msg = e.what();
    if (msg.empty()) finding("ldc::Error with an empty message");
    if (!file.empty() && msg.find(file) == std::string::npos)
      finding("ldc::Error does not name the file " + file + ": " + msg);
  } catch (const std::exception& e) {
    finding(std::string("exception other than ldc::Error (the CLI calls it an internal error): ") +
            e.what());
  } catch (...) {
    finding("non-std exception");
  }
}

/// The input written to scratch/input<ext>, then `read(path)` under expect_clean.
template <typename Read>
void via_file(const char* ext, const std::uint8_t* data, std::size_t size, Read read) {
  const std::filesystem::path path = fresh_file(std::string("input") + ext);
  write_bytes(path, data, size);
  expect_clean(path.filename().string(), [&] { read(path.string()); });
}

}  // namespace ldc::fuzz

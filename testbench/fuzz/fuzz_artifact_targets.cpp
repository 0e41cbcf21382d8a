// SPDX-License-Identifier: Apache-2.0
// Harnesses of the readers in host/artifacts: the ROM formats and core.json with its ROMs.
#include <nlohmann/json.hpp>

#include "host/artifacts/core_file.h"
#include "host/artifacts/rom_files.h"
#include "host/util/sha256.h"
#include "testbench/fuzz/fuzz_harness.h"

namespace ldc::fuzz {
namespace {

// The ROM readers get the word width from the first byte (1..64), the file from the rest.
template <char... kExt>
void rom(const std::uint8_t* d, std::size_t n) {
  static const char ext[] = {'.', kExt..., '\0'};
  if (n == 0) return;
  const int bits = 1 + d[0] % 64;
  via_file(ext, d + 1, n - 1, [bits](const std::string& p) { (void)read_rom_file(p, bits); });
}

// core.json followed by the bytes of its binary ROMs, each part after a "\n#ROM#\n" line. When
// the JSON parses, every binary-le ROM entry whose "file" is a plain name gets the next part and
// its true SHA-256, so mutations reach the checks behind the hash (sizes, registers, generator
// parameters) instead of stopping at "the ROM was modified".
void core(const std::uint8_t* d, std::size_t n) {
  const std::string input(reinterpret_cast<const char*>(d), n);
  const std::string sep = "\n#ROM#\n";
  std::vector<std::string> parts;
  for (std::size_t at = 0;;) {
    const std::size_t next = input.find(sep, at);
    parts.push_back(input.substr(at, next == std::string::npos ? std::string::npos : next - at));
    if (next == std::string::npos) break;
    at = next + sep.size();
  }
  const std::filesystem::path path = fresh_file("core.json");
  std::string text = parts[0];
  nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_discarded() && doc.is_object() && doc.contains("roms") && doc["roms"].is_array()) {
    std::size_t next_part = 1;
    for (auto& r : doc["roms"]) {
      if (next_part >= parts.size()) break;
      if (!r.is_object() || !r.contains("file") || !r["file"].is_string()) continue;
      if (r.value("format", nlohmann::json()) != "binary-le") continue;
      const std::string file = r["file"].get<std::string>();
      if (file.empty() || file == "." || file == ".." || file == "core.json" ||
          file.find('/') != std::string::npos || file.find('\0') != std::string::npos)
        continue;
      const std::string& bytes = parts[next_part++];
      write_bytes(scratch() / file, reinterpret_cast<const std::uint8_t*>(bytes.data()),
                  bytes.size());
      r["sha256"] = sha256_hex_string(bytes);
    }
    text = doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  write_bytes(path, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  // Errors about a ROM name the ROM file rather than core.json; both are in the scratch folder.
  expect_clean(scratch().filename().string(), [&] { (void)load_core(path.string()); });
}

const Registrar kRegistrar{
    {"core", core, "load_core: core.json and its binary ROMs (host/artifacts/core_file)"},
    {"rom_mem", rom<'m', 'e', 'm'>, "read_rom_file .mem (host/artifacts/rom_mem)"},
    {"rom_coe", rom<'c', 'o', 'e'>, "read_rom_file .coe (host/artifacts/rom_coe)"},
    {"rom_mif", rom<'m', 'i', 'f'>, "read_rom_file .mif (host/artifacts/rom_mif)"},
    {"rom_bin", rom<'b', 'i', 'n'>, "read_rom_file .bin (host/artifacts/rom_bin)"},
};

}  // namespace
}  // namespace ldc::fuzz

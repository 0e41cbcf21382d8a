// SPDX-License-Identifier: Apache-2.0
// ROM image files by extension (.mem, .coe, .mif, .h, .bin); the formats are in rom_<format>.cpp.
#include "host/artifacts/rom_files.h"

#include <filesystem>

#include "host/artifacts/rom_text.h"
#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace {

std::string extension_of(const std::string& path) {
  return rom_text::lower(std::filesystem::path(path).extension().string());
}

}  // namespace

int rom_hex_digits(int bits) {
  return (bits + 3) / 4;
}

void write_rom_file(const std::string& path, const RomImage& rom) {
  const std::string ext = extension_of(path);
  if (ext != ".mem" && ext != ".coe" && ext != ".mif" && ext != ".h" && ext != ".bin") {
    throw Error(path + ": unknown ROM file extension '" + ext + "' (.mem, .coe, .mif, .h, .bin)",
                Error::kUsage);
  }
  std::string text;
  std::vector<std::uint8_t> bytes;
  try {
    if (ext == ".mem") text = rom_to_mem(rom);
    if (ext == ".coe") text = rom_to_coe(rom);
    if (ext == ".mif") text = rom_to_mif(rom);
    if (ext == ".h") text = rom_to_c_header(rom, rom.name);
    if (ext == ".bin") bytes = rom_to_bin(rom);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what(), e.code());
  }
  if (ext == ".bin") {
    atomic_write_bytes(path, bytes);
  } else {
    atomic_write_text(path, text);
  }
}

RomImage read_rom_file(const std::string& path, int bits) {
  const std::string ext = extension_of(path);
  if (ext != ".mem" && ext != ".coe" && ext != ".mif" && ext != ".bin") {
    throw Error(path + ": unknown ROM file extension '" + ext + "' (.mem, .coe, .mif, .bin)");
  }
  if (ext == ".bin") {
    const std::vector<std::uint8_t> bytes = read_file_bytes(path);
    try {
      return rom_from_bin(bytes, bits);
    } catch (const Error& e) {
      throw Error(path + ": " + e.what(), e.code());
    }
  }
  const std::string text = read_file_text(path);
  try {
    if (ext == ".mem") return rom_from_mem(text, bits);
    if (ext == ".coe") return rom_from_coe(text, bits);
    return rom_from_mif(text);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what(), e.code());
  }
}

}  // namespace ldc

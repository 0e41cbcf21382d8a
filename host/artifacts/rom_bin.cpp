// SPDX-License-Identifier: Apache-2.0
// Raw little-endian binary (.bin) ROM files: writer and strict reader.
#include <cctype>
#include <cstdint>
#include <string>
#include <vector>

#include "host/artifacts/rom_files.h"
#include "host/artifacts/rom_text.h"
#include "host/util/error.h"

namespace ldc {

using namespace rom_text;

std::vector<std::uint8_t> rom_to_bin(const RomImage& rom) {
  check_rom(rom, "rom_to_bin");
  const std::size_t bytes = static_cast<std::size_t>((rom.bits + 7) / 8);
  std::vector<std::uint8_t> out;
  out.reserve(bytes * rom.words.size());
  for (std::uint64_t w : rom.words) {
    for (std::size_t b = 0; b < bytes; ++b) out.push_back(static_cast<std::uint8_t>(w >> (8 * b)));
  }
  return out;
}

RomImage rom_from_bin(const std::vector<std::uint8_t>& bytes, int bits) {
  check_bits_arg("bin", bits);
  const std::size_t per_word = static_cast<std::size_t>((bits + 7) / 8);
  if (bytes.empty()) throw Error("bin: no words in ROM image");
  if (bytes.size() % per_word != 0) {
    throw Error("bin: size " + std::to_string(bytes.size()) + " bytes is not a multiple of " +
                std::to_string(per_word) + " bytes per " + std::to_string(bits) + "-bit word");
  }
  RomImage rom;
  rom.bits = bits;
  rom.words.reserve(bytes.size() / per_word);
  for (std::size_t off = 0; off < bytes.size(); off += per_word) {
    std::uint64_t w = 0;
    for (std::size_t b = 0; b < per_word; ++b) {
      w |= static_cast<std::uint64_t>(bytes[off + b]) << (8 * b);
    }
    if (!fits(w, bits)) {
      throw Error("bin: byte offset " + std::to_string(off) + ": word " + hex_value(w) +
                  " does not fit in " + std::to_string(bits) + " bits");
    }
    rom.words.push_back(w);
  }
  return rom;
}

}  // namespace ldc

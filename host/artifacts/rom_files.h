// SPDX-License-Identifier: Apache-2.0
// ROM / coefficient images: writers and strict readers for .mem, .coe, .mif, C header and .bin.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ldc {

/// A ROM: `words` are unsigned values of `bits` bits each (bits 1..64), LSB-justified.
/// `name` is free text for the file header (no control characters, no leading/trailing blanks).
struct RomImage {
  int bits = 0;
  std::vector<std::uint64_t> words;
  std::string name;
};

/// Hex digits per word in the text formats: ceil(bits / 4).
int rom_hex_digits(int bits);

// Writers. All throw ldc::Error (kOutput) if bits is outside 1..64, the ROM has no words, a
// word does not fit in `bits`, or the name has control characters or leading/trailing blanks.
// Hex digits are lower case and zero-padded to exactly rom_hex_digits(bits).

/// Verilog $readmemh: a `//` comment header (name, width, depth), then one word per line.
std::string rom_to_mem(const RomImage& rom);
/// Xilinx .coe: `;` comment header, memory_initialization_radix=16;
/// memory_initialization_vector= one word per line, comma-separated, ending with `;`.
std::string rom_to_coe(const RomImage& rom);
/// Intel .mif: `--` comment header, WIDTH, DEPTH, ADDRESS_RADIX=HEX, DATA_RADIX=HEX,
/// CONTENT BEGIN, one `addr : word;` line per word, END;
std::string rom_to_mif(const RomImage& rom);
/// C/C++ header: include guard, <stdint.h>, `#define <SYMBOL>_DEPTH` and `<SYMBOL>_WIDTH`
/// (SYMBOL = symbol upper-cased) and `static const uintN_t symbol[SYMBOL_DEPTH]`, N the smallest
/// of 8/16/32/64 holding `bits`. ldc::Error if symbol is not a C identifier.
std::string rom_to_c_header(const RomImage& rom, const std::string& symbol);
/// Raw little-endian binary, ceil(bits/8) bytes per word, no header.
std::vector<std::uint8_t> rom_to_bin(const RomImage& rom);

// Strict readers: ldc::Error (kInput) naming the line (or byte offset for .bin) on bad syntax,
// a word with the wrong number of hex digits (exactly rom_hex_digits(bits) required), a value
// wider than `bits`, an empty ROM, or a header that contradicts the data. The name comes from
// the writer's "name:" header comment when present.

/// One hex word per line; blank lines and `//` comments (whole-line or trailing) allowed.
/// `@address` directives, `/* */` comments and several words on one line are rejected.
/// A "// width: B bits, depth: D words" header, if present, must match `bits` and the data.
RomImage rom_from_mem(const std::string& text, int bits);
/// `;` comment lines; memory_initialization_radix (must be 16) before
/// memory_initialization_vector (values separated by commas and/or white space, ending with `;`).
/// Keywords are case-insensitive; unknown or repeated keywords are rejected.
RomImage rom_from_coe(const std::string& text, int bits);
/// `--` and `%...%` comments; WIDTH (1..64), DEPTH, ADDRESS_RADIX=HEX, DATA_RADIX=HEX (all
/// required, any order), then CONTENT BEGIN ... END; with `addr : word;` or `[a..b] : word;`
/// entries. Every address 0..DEPTH-1 must be given exactly once. bits = WIDTH.
RomImage rom_from_mif(const std::string& text);
/// Size must be a multiple of ceil(bits/8); unused high bits of each word must be zero.
RomImage rom_from_bin(const std::vector<std::uint8_t>& bytes, int bits);

/// Writes `rom` to `path` atomically in the format named by the extension: .mem, .coe, .mif,
/// .h (symbol = rom.name, which must then be a C identifier) or .bin. ldc::Error naming the file.
void write_rom_file(const std::string& path, const RomImage& rom);
/// Reads a .mem, .coe, .mif or .bin file (bits ignored for .mif, which carries WIDTH); parse
/// errors are re-thrown with the file name in front.
RomImage read_rom_file(const std::string& path, int bits);

}  // namespace ldc

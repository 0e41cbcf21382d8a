// SPDX-License-Identifier: Apache-2.0
// C/C++ header ROM files (a static const array): writer.
#include <cctype>
#include <cstdint>
#include <string>
#include <vector>

#include "host/artifacts/rom_files.h"
#include "host/artifacts/rom_text.h"
#include "host/util/error.h"

namespace ldc {
namespace {

using namespace rom_text;

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!is_word_char(c) || static_cast<unsigned char>(c) > 127) return false;
  }
  return true;
}

}  // namespace

std::string rom_to_c_header(const RomImage& rom, const std::string& symbol) {
  check_rom(rom, "rom_to_c_header");
  if (!is_c_identifier(symbol)) {
    throw Error("rom_to_c_header: '" + symbol + "' is not a C identifier", Error::kOutput);
  }
  if (!rom.name.empty() && rom.name.back() == '\\') {
    throw Error("rom_to_c_header: ROM name ends in a backslash", Error::kOutput);
  }
  std::string macro = symbol;
  for (char& c : macro) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const int type_bits = rom.bits <= 8 ? 8 : rom.bits <= 16 ? 16 : rom.bits <= 32 ? 32 : 64;
  const char* suffix = type_bits == 64 ? "ull" : type_bits == 32 ? "u" : "";
  const std::string guard = "LDC_ROM_" + macro + "_H";
  std::string s = header_lines(rom, "//");
  s += "#ifndef " + guard + "\n#define " + guard + "\n\n#include <stdint.h>\n\n";
  s += "#define " + macro + "_DEPTH " + std::to_string(rom.words.size()) + "\n";
  s += "#define " + macro + "_WIDTH " + std::to_string(rom.bits) + "\n\n";
  s += "static const uint" + std::to_string(type_bits) + "_t " + symbol + "[" + macro +
       "_DEPTH] = {\n";
  const int digits = rom_hex_digits(rom.bits);
  constexpr std::size_t kPerLine = 8;
  for (std::size_t i = 0; i < rom.words.size(); ++i) {
    s += (i % kPerLine == 0 ? "    " : " ");
    s += "0x" + hex_word(rom.words[i], digits) + suffix + ",";
    if (i % kPerLine == kPerLine - 1 || i + 1 == rom.words.size()) s += "\n";
  }
  s += "};\n\n#endif  // " + guard + "\n";
  return s;
}

}  // namespace ldc

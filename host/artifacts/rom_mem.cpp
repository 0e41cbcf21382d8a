// SPDX-License-Identifier: Apache-2.0
// Verilog $readmemh (.mem) ROM files: writer and strict reader.
#include <cctype>
#include <cstdint>
#include <string>
#include <vector>

#include "host/artifacts/rom_files.h"
#include "host/artifacts/rom_text.h"
#include "host/util/error.h"

namespace ldc {

using namespace rom_text;

std::string rom_to_mem(const RomImage& rom) {
  check_rom(rom, "rom_to_mem");
  std::string s = header_lines(rom, "//");
  s += "// Verilog $readmemh image: one hex word per line, address 0 first\n";
  const int digits = rom_hex_digits(rom.bits);
  for (std::uint64_t w : rom.words) s += hex_word(w, digits) + "\n";
  return s;
}

RomImage rom_from_mem(const std::string& text, int bits) {
  check_bits_arg("mem", bits);
  RomImage rom;
  rom.bits = bits;
  HeaderInfo h;
  const std::vector<std::string> lines = split_lines(text);
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const int line = static_cast<int>(li) + 1;
    std::string s = lines[li];
    const std::size_t comment = s.find("//");
    if (comment != std::string::npos) {
      if (trim(s.substr(0, comment)).empty()) scan_header_comment(s.substr(comment + 2), line, h);
      s = s.substr(0, comment);
    }
    const std::string t = trim(s);
    if (t.empty()) continue;
    if (t.find("/*") != std::string::npos) fail("mem", line, "/* */ comments are not supported");
    if (t[0] == '@') fail("mem", line, "@address directives are not supported");
    for (char c : t) {
      if (std::isspace(static_cast<unsigned char>(c))) {
        fail("mem", line, "more than one word on the line ('" + t + "')");
      }
    }
    rom.words.push_back(parse_hex_word("mem", t, bits, line));
  }
  if (rom.words.empty()) throw Error("mem: no words in ROM image");
  check_header("mem", h, bits, rom.words.size());
  rom.name = h.name;
  return rom;
}

}  // namespace ldc

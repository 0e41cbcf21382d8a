// SPDX-License-Identifier: Apache-2.0
// Xilinx .coe ROM files: writer, lexer and strict reader.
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

// .coe: `;` as the first non-blank character of a line between statements starts a comment line.
std::vector<Token> lex_coe(const std::string& text, HeaderInfo& h) {
  std::vector<Token> tokens;
  const std::vector<std::string> lines = split_lines(text);
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const std::string& s = lines[li];
    const int line = static_cast<int>(li) + 1;
    const bool between = tokens.empty() || tokens.back().text == ";";
    const std::string t = trim(s);
    if (between && !t.empty() && t[0] == ';') {
      scan_header_comment(t.substr(1), line, h);
      continue;
    }
    std::size_t i = 0;
    while (i < s.size()) {
      const char c = s[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (is_word_char(c)) {
        std::size_t j = i;
        while (j < s.size() && is_word_char(s[j])) ++j;
        tokens.push_back({Token::kWord, s.substr(i, j - i), line});
        i = j;
      } else if (c == '=' || c == ',' || c == ';') {
        tokens.push_back({Token::kPunct, std::string(1, c), line});
        ++i;
      } else {
        fail("coe", line, std::string("unexpected character '") + c + "'");
      }
    }
  }
  tokens.push_back({Token::kEnd, "", last_line(lines)});
  return tokens;
}

}  // namespace

std::string rom_to_coe(const RomImage& rom) {
  check_rom(rom, "rom_to_coe");
  std::string s = header_lines(rom, ";");
  s += "memory_initialization_radix=16;\nmemory_initialization_vector=\n";
  const int digits = rom_hex_digits(rom.bits);
  for (std::size_t i = 0; i < rom.words.size(); ++i) {
    s += hex_word(rom.words[i], digits) + (i + 1 == rom.words.size() ? ";\n" : ",\n");
  }
  return s;
}

RomImage rom_from_coe(const std::string& text, int bits) {
  check_bits_arg("coe", bits);
  RomImage rom;
  rom.bits = bits;
  HeaderInfo h;
  TokenReader r("coe", lex_coe(text, h));
  bool have_radix = false;
  bool have_vector = false;
  while (r.peek().kind != Token::kEnd) {
    const Token key = r.expect_word("a keyword");
    const std::string k = lower(key.text);
    if (k == "memory_initialization_radix") {
      if (have_radix) fail("coe", key.line, "memory_initialization_radix given twice");
      have_radix = true;
      r.expect_punct("=");
      const Token radix = r.expect_word("a radix");
      if (radix.text != "16") {
        fail("coe", radix.line, "unsupported radix " + radix.text + " (only 16 is read)");
      }
      r.expect_punct(";");
    } else if (k == "memory_initialization_vector") {
      if (have_vector) fail("coe", key.line, "memory_initialization_vector given twice");
      if (!have_radix) {
        fail("coe", key.line, "memory_initialization_vector before memory_initialization_radix");
      }
      have_vector = true;
      r.expect_punct("=");
      for (;;) {
        if (r.peek().kind == Token::kEnd) {
          fail("coe", r.peek().line, "memory_initialization_vector not terminated by ';'");
        }
        const Token value = r.expect_word("a hex word");
        rom.words.push_back(parse_hex_word("coe", value.text, bits, value.line));
        if (r.at_punct(";")) {
          r.next();
          break;
        }
        if (r.at_punct(",")) r.next();
      }
    } else {
      fail("coe", key.line, "unknown keyword '" + key.text + "'");
    }
  }
  if (!have_vector) fail("coe", r.peek().line, "no memory_initialization_vector");
  check_header("coe", h, bits, rom.words.size());
  rom.name = h.name;
  return rom;
}

}  // namespace ldc

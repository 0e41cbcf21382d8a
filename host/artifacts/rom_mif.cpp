// SPDX-License-Identifier: Apache-2.0
// Intel .mif ROM files: writer, lexer and strict reader.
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

constexpr std::uint64_t kMaxMifDepth = std::uint64_t{1} << 24;

// .mif: `--` to end of line and `%...%` (may span lines) are comments.
std::vector<Token> lex_mif(const std::string& text, HeaderInfo& h) {
  std::vector<Token> tokens;
  const std::vector<std::string> lines = split_lines(text);
  bool in_block = false;
  int block_line = 0;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const std::string& s = lines[li];
    const int line = static_cast<int>(li) + 1;
    std::size_t i = 0;
    while (i < s.size()) {
      const char c = s[i];
      if (in_block) {
        if (c == '%') in_block = false;
        ++i;
      } else if (c == '%') {
        in_block = true;
        block_line = line;
        ++i;
      } else if (c == '-' && i + 1 < s.size() && s[i + 1] == '-') {
        scan_header_comment(s.substr(i + 2), line, h);
        break;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (is_word_char(c)) {
        std::size_t j = i;
        while (j < s.size() && is_word_char(s[j])) ++j;
        tokens.push_back({Token::kWord, s.substr(i, j - i), line});
        i = j;
      } else if (c == '.' && i + 1 < s.size() && s[i + 1] == '.') {
        tokens.push_back({Token::kPunct, "..", line});
        i += 2;
      } else if (c == '=' || c == ';' || c == ':' || c == '[' || c == ']') {
        tokens.push_back({Token::kPunct, std::string(1, c), line});
        ++i;
      } else {
        fail("mif", line, std::string("unexpected character '") + c + "'");
      }
    }
  }
  if (in_block) fail("mif", block_line, "unterminated % comment");
  tokens.push_back({Token::kEnd, "", last_line(lines)});
  return tokens;
}

}  // namespace

std::string rom_to_mif(const RomImage& rom) {
  check_rom(rom, "rom_to_mif");
  std::string s = header_lines(rom, "--");
  s += "WIDTH=" + std::to_string(rom.bits) + ";\nDEPTH=" + std::to_string(rom.words.size()) +
       ";\nADDRESS_RADIX=HEX;\nDATA_RADIX=HEX;\n\nCONTENT BEGIN\n";
  int addr_digits = 1;
  for (std::uint64_t last = rom.words.size() - 1; last > 0xf; last >>= 4) ++addr_digits;
  const int digits = rom_hex_digits(rom.bits);
  for (std::size_t i = 0; i < rom.words.size(); ++i) {
    s += "\t" + hex_word(i, addr_digits) + " : " + hex_word(rom.words[i], digits) + ";\n";
  }
  s += "END;\n";
  return s;
}

RomImage rom_from_mif(const std::string& text) {
  HeaderInfo h;
  TokenReader r("mif", lex_mif(text, h));
  std::uint64_t width = 0;
  std::uint64_t depth = 0;
  bool have_addr_radix = false;
  bool have_data_radix = false;
  for (;;) {
    const Token key = r.expect_word("WIDTH, DEPTH, ADDRESS_RADIX, DATA_RADIX or CONTENT");
    std::string k = key.text;
    for (char& c : k) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (k == "CONTENT") {
      const Token begin = r.expect_word("BEGIN");
      if (lower(begin.text) != "begin") fail("mif", begin.line, "expected BEGIN after CONTENT");
      if (width == 0) fail("mif", key.line, "CONTENT before WIDTH");
      if (depth == 0) fail("mif", key.line, "CONTENT before DEPTH");
      if (!have_addr_radix) fail("mif", key.line, "CONTENT before ADDRESS_RADIX");
      if (!have_data_radix) fail("mif", key.line, "CONTENT before DATA_RADIX");
      break;
    }
    r.expect_punct("=");
    const Token value = r.expect_word("a value for " + k);
    if (k == "WIDTH" || k == "DEPTH") {
      std::uint64_t& slot = k == "WIDTH" ? width : depth;
      if (slot != 0) fail("mif", key.line, k + " given twice");
      const std::uint64_t limit = k == "WIDTH" ? 64 : kMaxMifDepth;
      slot = parse_unsigned("mif", value.text, 10, value.line, limit, k);
      if (slot == 0) fail("mif", value.line, k + " must be at least 1");
    } else if (k == "ADDRESS_RADIX" || k == "DATA_RADIX") {
      bool& seen = k == "ADDRESS_RADIX" ? have_addr_radix : have_data_radix;
      if (seen) fail("mif", key.line, k + " given twice");
      seen = true;
      const std::string v = lower(value.text);
      if (v != "hex") {
        if (v == "bin" || v == "oct" || v == "dec" || v == "uns") {
          fail("mif", value.line, "unsupported " + k + "=" + value.text + " (only HEX is read)");
        }
        fail("mif", value.line, "unknown radix '" + value.text + "'");
      }
    } else {
      fail("mif", key.line, "unknown keyword '" + key.text + "'");
    }
    r.expect_punct(";");
  }
  const int bits = static_cast<int>(width);
  std::vector<std::uint64_t> words(static_cast<std::size_t>(depth));
  std::vector<int> given_at(static_cast<std::size_t>(depth), 0);
  for (;;) {
    std::uint64_t first = 0;
    std::uint64_t last = 0;
    int entry_line = r.peek().line;
    if (r.at_punct("[")) {
      r.next();
      const Token a = r.expect_word("an address");
      first = parse_unsigned("mif", a.text, 16, a.line, ~std::uint64_t{0}, "address");
      r.expect_punct("..");
      const Token b = r.expect_word("an address");
      last = parse_unsigned("mif", b.text, 16, b.line, ~std::uint64_t{0}, "address");
      r.expect_punct("]");
      if (last < first)
        fail("mif", b.line, "address range [" + a.text + ".." + b.text + "] is empty");
    } else {
      const Token a = r.expect_word("an address or END");
      if (lower(a.text) == "end") {
        r.expect_punct(";");
        break;
      }
      first = parse_unsigned("mif", a.text, 16, a.line, ~std::uint64_t{0}, "address");
      last = first;
      entry_line = a.line;
    }
    if (last >= depth) {
      fail("mif", entry_line,
           "address " + hex_value(last) + " outside DEPTH " + std::to_string(depth));
    }
    r.expect_punct(":");
    const Token data = r.expect_word("a data word");
    const std::uint64_t value = parse_hex_word("mif", data.text, bits, data.line);
    if (!r.at_punct(";")) {
      fail("mif", r.peek().line,
           "expected ';' after the data word (one word per entry), got " +
               TokenReader::describe(r.peek()));
    }
    r.next();
    for (std::uint64_t a = first; a <= last; ++a) {
      const std::size_t ai = static_cast<std::size_t>(a);
      if (given_at[ai] != 0) {
        fail("mif", entry_line,
             "address " + hex_value(a) + " given twice (first at line " +
                 std::to_string(given_at[ai]) + ")");
      }
      given_at[ai] = entry_line;
      words[ai] = value;
    }
  }
  if (r.peek().kind != Token::kEnd) {
    fail("mif", r.peek().line, "text after END; (" + TokenReader::describe(r.peek()) + ")");
  }
  for (std::size_t a = 0; a < given_at.size(); ++a) {
    if (given_at[a] == 0) {
      fail("mif", r.peek().line, "address " + hex_value(a) + " has no value");
    }
  }
  check_header("mif", h, bits, words.size());
  RomImage rom;
  rom.bits = bits;
  rom.words = std::move(words);
  rom.name = h.name;
  return rom;
}

}  // namespace ldc

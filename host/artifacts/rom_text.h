// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the ROM file formats (internal to host/artifacts): hex words, the name/width
// header comments, the checks every writer and reader makes, and the .coe / .mif token reader.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "host/artifacts/rom_files.h"

namespace ldc::rom_text {

/// What a reader learnt from the writer's header comments.
struct HeaderInfo {
  std::string name;
  bool has_shape = false;
  int bits = 0;
  std::size_t depth = 0;
  int line = 0;
};

/// True if `value` has no bits above the low `bits` (bits 1..64).
bool fits(std::uint64_t value, int bits);
/// `value` as exactly `digits` lower-case hex digits, zero-padded.
std::string hex_word(std::uint64_t value, int digits);
/// `value` as 0x... for messages.
std::string hex_value(std::uint64_t value);
/// `s` without leading and trailing white space.
std::string trim(const std::string& s);
/// `s` in lower case (ASCII).
std::string lower(std::string s);
/// Lines of `text` (LF or CRLF), the last one possibly empty.
std::vector<std::string> split_lines(const std::string& text);
/// Line number of the end of the text: the last line, not the empty one after a final newline.
int last_line(const std::vector<std::string>& lines);
/// The writers' checks (see rom_files.h); ldc::Error(kOutput) prefixed with `what`.
void check_rom(const RomImage& rom, const char* what);
/// Comment header lines shared by the text formats, each after the format's comment marker.
std::string header_lines(const RomImage& rom, const std::string& marker);
/// Throws ldc::Error("<fmt> line <line>: <msg>") (kInput).
[[noreturn]] void fail(const char* fmt, int line, const std::string& msg);
/// ldc::Error unless 1 <= bits <= 64.
void check_bits_arg(const char* fmt, int bits);
/// Reads a writer's "name:" or "width: B bits, depth: D words" header; `comment` is the text
/// after the comment marker.
void scan_header_comment(const std::string& comment, int line, HeaderInfo& h);
/// ldc::Error if the header comment (when present) contradicts `bits` or the word count.
void check_header(const char* fmt, const HeaderInfo& h, int bits, std::size_t words);
/// A data word of exactly rom_hex_digits(bits) hex digits that fits in `bits`.
std::uint64_t parse_hex_word(const char* fmt, const std::string& token, int bits, int line);
/// Unsigned number (hex or decimal) of any digit count, with overflow and limit checks.
std::uint64_t parse_unsigned(const char* fmt, const std::string& token, int base, int line,
                             std::uint64_t limit, const std::string& what);
/// [A-Za-z0-9_].
bool is_word_char(char c);

/// Token of the .coe / .mif lexers.
struct Token {
  enum Kind { kWord, kPunct, kEnd } kind = kEnd;
  std::string text;
  int line = 0;
};

/// Sequential reader over a token list with "expected X" errors.
class TokenReader {
 public:
  TokenReader(const char* fmt, std::vector<Token> tokens) : fmt_(fmt), tokens_(std::move(tokens)) {}
  const Token& peek() const { return tokens_[pos_]; }
  Token next() {
    Token t = tokens_[pos_];
    if (t.kind != Token::kEnd) ++pos_;
    return t;
  }
  Token expect_word(const std::string& what) {
    Token t = next();
    if (t.kind != Token::kWord) fail(fmt_, t.line, "expected " + what + ", got " + describe(t));
    return t;
  }
  void expect_punct(const std::string& p) {
    const Token t = next();
    if (t.kind != Token::kPunct || t.text != p) {
      fail(fmt_, t.line, "expected '" + p + "', got " + describe(t));
    }
  }
  bool at_punct(const std::string& p) const {
    return peek().kind == Token::kPunct && peek().text == p;
  }
  static std::string describe(const Token& t) {
    return t.kind == Token::kEnd ? std::string("end of file") : "'" + t.text + "'";
  }

 private:
  const char* fmt_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

}  // namespace ldc::rom_text

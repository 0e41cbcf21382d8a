// SPDX-License-Identifier: Apache-2.0
// ROM image writers and strict readers (.mem, .coe, .mif, C header, .bin); see rom_files.h.
#include "host/artifacts/rom_files.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <utility>

#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace {

constexpr std::uint64_t kMaxMifDepth = std::uint64_t{1} << 24;

bool fits(std::uint64_t value, int bits) {
  return bits >= 64 || (value >> bits) == 0;
}

std::string hex_word(std::uint64_t value, int digits) {
  static const char kDigits[] = "0123456789abcdef";
  std::string s(static_cast<std::size_t>(digits), '0');
  for (int i = digits - 1; i >= 0; --i) {
    s[static_cast<std::size_t>(i)] = kDigits[value & 0xf];
    value >>= 4;
  }
  return s;
}

std::string hex_value(std::uint64_t value) {
  std::ostringstream os;
  os << "0x" << std::hex << value;
  return os.str();
}

std::string trim(const std::string& s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

/// Line number of the end of the text: the last line, not the empty one after a final newline.
int last_line(const std::vector<std::string>& lines) {
  std::size_t n = lines.size();
  if (n > 1 && lines.back().empty()) --n;
  return static_cast<int>(n);
}

// ---- writer side -------------------------------------------------------------------------

void check_rom(const RomImage& rom, const char* what) {
  const std::string w(what);
  if (rom.bits < 1 || rom.bits > 64) {
    throw Error(w + ": ROM width " + std::to_string(rom.bits) + " bits outside 1..64",
                Error::kOutput);
  }
  if (rom.words.empty()) throw Error(w + ": ROM '" + rom.name + "' has no words", Error::kOutput);
  for (std::size_t i = 0; i < rom.words.size(); ++i) {
    if (!fits(rom.words[i], rom.bits)) {
      throw Error(w + ": word " + std::to_string(i) + " = " + hex_value(rom.words[i]) +
                      " does not fit in " + std::to_string(rom.bits) + " bits",
                  Error::kOutput);
    }
  }
  for (char c : rom.name) {
    if (std::iscntrl(static_cast<unsigned char>(c))) {
      throw Error(w + ": ROM name contains a control character", Error::kOutput);
    }
  }
  if (trim(rom.name) != rom.name) {
    throw Error(w + ": ROM name '" + rom.name + "' has leading or trailing blanks", Error::kOutput);
  }
}

// Comment header lines shared by the text formats, each after the format's comment marker.
std::string header_lines(const RomImage& rom, const std::string& marker) {
  std::string s;
  if (!rom.name.empty()) s += marker + " name: " + rom.name + "\n";
  s += marker + " width: " + std::to_string(rom.bits) +
       " bits, depth: " + std::to_string(rom.words.size()) + " words\n";
  return s;
}

// ---- reader side -------------------------------------------------------------------------

/// What a reader learnt from the writer's header comments.
struct HeaderInfo {
  std::string name;
  bool has_shape = false;
  int bits = 0;
  std::size_t depth = 0;
  int line = 0;
};

[[noreturn]] void fail(const char* fmt, int line, const std::string& msg) {
  throw Error(std::string(fmt) + " line " + std::to_string(line) + ": " + msg);
}

void check_bits_arg(const char* fmt, int bits) {
  if (bits < 1 || bits > 64) {
    throw Error(std::string(fmt) + ": ROM width " + std::to_string(bits) + " bits outside 1..64");
  }
}

// `comment` is the text after the comment marker.
void scan_header_comment(const std::string& comment, int line, HeaderInfo& h) {
  const std::string c = trim(comment);
  if (c.rfind("name:", 0) == 0) {
    if (h.name.empty()) h.name = trim(c.substr(5));
    return;
  }
  if (c.rfind("width:", 0) != 0) return;
  int bits = 0;
  unsigned long long depth = 0;
  int consumed = 0;
  // Only the writer's exact form is a header; any other "width:" comment is just a comment.
  if (h.has_shape ||
      std::sscanf(c.c_str(), "width: %d bits, depth: %llu words%n", &bits, &depth, &consumed) !=
          2 ||
      static_cast<std::size_t>(consumed) != c.size()) {
    return;
  }
  h.has_shape = true;
  h.bits = bits;
  h.depth = static_cast<std::size_t>(depth);
  h.line = line;
}

void check_header(const char* fmt, const HeaderInfo& h, int bits, std::size_t words) {
  if (!h.has_shape) return;
  if (h.bits != bits) {
    fail(fmt, h.line,
         "header says " + std::to_string(h.bits) + " bits, reader expects " + std::to_string(bits));
  }
  if (h.depth != words) {
    fail(fmt, h.line,
         "header says " + std::to_string(h.depth) + " words, file holds " + std::to_string(words));
  }
}

std::uint64_t parse_hex_word(const char* fmt, const std::string& token, int bits, int line) {
  const int digits = rom_hex_digits(bits);
  for (char c : token) {
    if (!std::isxdigit(static_cast<unsigned char>(c))) {
      fail(fmt, line, "'" + token + "' is not a hex number");
    }
  }
  if (static_cast<int>(token.size()) != digits) {
    fail(fmt, line,
         "word '" + token + "' has " + std::to_string(token.size()) + " hex digits, expected " +
             std::to_string(digits) + " for " + std::to_string(bits) + " bits");
  }
  const std::uint64_t value = std::stoull(token, nullptr, 16);
  if (!fits(value, bits)) {
    fail(fmt, line,
         "value " + hex_value(value) + " does not fit in " + std::to_string(bits) + " bits");
  }
  return value;
}

/// Unsigned number (hex or decimal) of any digit count, with overflow and limit checks.
std::uint64_t parse_unsigned(const char* fmt, const std::string& token, int base, int line,
                             std::uint64_t limit, const std::string& what) {
  if (token.empty()) fail(fmt, line, "empty " + what);
  std::uint64_t value = 0;
  for (char c : token) {
    const bool ok = base == 16 ? std::isxdigit(static_cast<unsigned char>(c)) != 0
                               : std::isdigit(static_cast<unsigned char>(c)) != 0;
    if (!ok)
      fail(fmt, line,
           what + " '" + token + "' is not a " +
               (base == 16 ? std::string("hex") : std::string("decimal")) + " number");
    const std::uint64_t digit =
        std::isdigit(static_cast<unsigned char>(c))
            ? static_cast<std::uint64_t>(c - '0')
            : static_cast<std::uint64_t>(std::tolower(static_cast<unsigned char>(c)) - 'a' + 10);
    if (value > (limit - digit) / static_cast<std::uint64_t>(base)) {
      fail(fmt, line, what + " '" + token + "' exceeds " + std::to_string(limit));
    }
    value = value * static_cast<std::uint64_t>(base) + digit;
  }
  return value;
}

/// Token of the .coe / .mif lexers.
struct Token {
  enum Kind { kWord, kPunct, kEnd } kind = kEnd;
  std::string text;
  int line = 0;
};

bool is_word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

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

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!is_word_char(c) || static_cast<unsigned char>(c) > 127) return false;
  }
  return true;
}

std::string extension_of(const std::string& path) {
  return lower(std::filesystem::path(path).extension().string());
}

}  // namespace

int rom_hex_digits(int bits) {
  return (bits + 3) / 4;
}

std::string rom_to_mem(const RomImage& rom) {
  check_rom(rom, "rom_to_mem");
  std::string s = header_lines(rom, "//");
  s += "// Verilog $readmemh image: one hex word per line, address 0 first\n";
  const int digits = rom_hex_digits(rom.bits);
  for (std::uint64_t w : rom.words) s += hex_word(w, digits) + "\n";
  return s;
}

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

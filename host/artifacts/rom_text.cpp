// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the ROM file formats: hex words, header comments, writer and reader checks.
#include "host/artifacts/rom_text.h"

#include <cctype>
#include <cstdio>
#include <sstream>

#include "host/util/error.h"

namespace ldc::rom_text {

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

int last_line(const std::vector<std::string>& lines) {
  std::size_t n = lines.size();
  if (n > 1 && lines.back().empty()) --n;
  return static_cast<int>(n);
}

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

std::string header_lines(const RomImage& rom, const std::string& marker) {
  std::string s;
  if (!rom.name.empty()) s += marker + " name: " + rom.name + "\n";
  s += marker + " width: " + std::to_string(rom.bits) +
       " bits, depth: " + std::to_string(rom.words.size()) + " words\n";
  return s;
}

[[noreturn]] void fail(const char* fmt, int line, const std::string& msg) {
  throw Error(std::string(fmt) + " line " + std::to_string(line) + ": " + msg);
}

void check_bits_arg(const char* fmt, int bits) {
  if (bits < 1 || bits > 64) {
    throw Error(std::string(fmt) + ": ROM width " + std::to_string(bits) + " bits outside 1..64");
  }
}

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

bool is_word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

}  // namespace ldc::rom_text

// SPDX-License-Identifier: Apache-2.0
// discorpy coefficient text files (xcenter, ycenter, factor0..n): read, write, convert.
#include "calib/discorpy_io.h"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <map>
#include <sstream>
#include <system_error>

#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

[[noreturn]] void fail(const std::string& origin, int line, const std::string& what) {
  std::ostringstream s;
  s << origin;
  if (line > 0) s << ":" << line;
  s << ": " << what;
  throw Error(s.str(), Error::kInput);
}

double parse_value(const std::string& v, const std::string& origin, int line,
                   const std::string& key) {
  double x = 0;
  const char* end = v.data() + v.size();
  const auto r = std::from_chars(v.data(), end, x);
  if (v.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(x)) {
    fail(origin, line, "the value of '" + key + "' is not a finite number: '" + v + "'");
  }
  return x;
}

std::string shortest(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  std::string s(buf, r.ptr);
  // Python's repr always shows a float as a float ("750.0", not "750").
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

DiscorpyCoefficients parse_discorpy_coefficients(const std::string& text,
                                                 const std::string& origin) {
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool have_x = false, have_y = false;
  DiscorpyCoefficients c;
  std::map<int, double> factors;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const auto sep = line.find_first_of("=:");
    if (sep == std::string::npos)
      fail(origin, line_no, "expected 'key = value' or 'key : value', got '" + line + "'");
    const std::string key = trim(line.substr(0, sep));
    const std::string value = trim(line.substr(sep + 1));
    const double v = parse_value(value, origin, line_no, key);
    if (key == "xcenter" || key == "ycenter") {
      bool& have = key == "xcenter" ? have_x : have_y;
      if (have) fail(origin, line_no, "'" + key + "' given twice");
      have = true;
      (key == "xcenter" ? c.xcenter : c.ycenter) = v;
    } else if (key.rfind("factor", 0) == 0 && key.size() > 6 &&
               key.find_first_not_of("0123456789", 6) == std::string::npos && key.size() <= 9) {
      const int idx = std::stoi(key.substr(6));
      if (!factors.emplace(idx, v).second) fail(origin, line_no, "'" + key + "' given twice");
    } else {
      fail(origin, line_no,
           "unknown key '" + key +
               "' (a discorpy coefficient file has xcenter, ycenter, factor0..n)");
    }
  }
  if (!have_x || !have_y)
    fail(origin, 0, std::string("missing ") + (!have_x ? "xcenter" : "ycenter"));
  if (factors.empty()) fail(origin, 0, "no factor0..n coefficients");
  int expect = 0;
  for (const auto& [idx, v] : factors) {
    if (idx != expect)
      fail(origin, 0,
           "factor" + std::to_string(expect) + " is missing (factors must be numbered 0..n)");
    c.factors.push_back(v);
    ++expect;
  }
  return c;
}

DiscorpyCoefficients read_discorpy_coefficients(const std::string& path) {
  return parse_discorpy_coefficients(read_file_text(path), path);
}

std::string format_discorpy_coefficients(const DiscorpyCoefficients& c) {
  std::string s = "xcenter = " + shortest(c.xcenter) + "\nycenter = " + shortest(c.ycenter) + "\n";
  for (std::size_t i = 0; i < c.factors.size(); ++i) {
    s += "factor" + std::to_string(i) + " = " + shortest(c.factors[i]) + "\n";
  }
  return s;
}

void write_discorpy_coefficients(const DiscorpyCoefficients& c, const std::string& path) {
  atomic_write_text(path, format_discorpy_coefficients(c));
}

LensModel discorpy_to_lens(const DiscorpyCoefficients& c, MapDirection direction, int image_width,
                           int image_height) {
  LensModel lens;
  lens.kind = LensKind::kRadial;
  lens.direction = direction;
  lens.image_width = image_width;
  lens.image_height = image_height;
  lens.xcenter = c.xcenter;
  lens.ycenter = c.ycenter;
  lens.radial = c.factors;
  return lens;
}

DiscorpyCoefficients lens_to_discorpy(const LensModel& lens) {
  if (lens.kind != LensKind::kRadial) {
    throw Error("only a radial lens can be written as discorpy coefficients, not " +
                    lens_kind_name(lens.kind),
                Error::kUsage);
  }
  return {lens.xcenter, lens.ycenter, lens.radial};
}

}  // namespace ldc

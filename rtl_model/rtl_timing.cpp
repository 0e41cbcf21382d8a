// SPDX-License-Identifier: Apache-2.0
// Timing presets and parsers for `ldc simulate` and the runners.
#include "rtl_model/rtl_timing.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "host/util/error.h"

namespace ldc {
namespace rtl {

namespace {

bool parse_int(const std::string& s, int& out) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  out = std::stoi(s);
  return true;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  if (!s.empty() && s.back() == sep) parts.push_back("");
  return parts;
}

VideoTiming preset(const char* name, int w, int h, int hb, int vb, double clk) {
  VideoTiming t;
  t.name = name;
  t.width = w;
  t.height = h;
  t.hblank = hb;
  t.vblank = vb;
  t.pixel_clock_hz = clk;
  return t;
}

}  // namespace

VideoTiming parse_timing(const std::string& spec) {
  if (spec == "1080p60") return preset("1080p60", 1920, 1080, 280, 45, 148.5e6);
  if (spec == "1080p30") return preset("1080p30", 1920, 1080, 280, 45, 74.25e6);
  if (spec == "720p60") return preset("720p60", 1280, 720, 370, 30, 74.25e6);
  if (spec == "640x480p60") return preset("640x480p60", 640, 480, 160, 45, 25.175e6);
  const std::string usage =
      "--timing: expected 1080p60, 1080p30, 720p60, 640x480p60 or "
      "WxH+HBLANK+VBLANK (e.g. 640x480+160+45), got '" +
      spec + "'";
  const std::vector<std::string> plus = split(spec, '+');
  if (plus.size() != 3) throw Error(usage, Error::kUsage);
  const std::size_t x = plus[0].find_first_of("xX");
  if (x == std::string::npos) throw Error(usage, Error::kUsage);
  VideoTiming t;
  t.name = spec;
  if (!parse_int(plus[0].substr(0, x), t.width) || !parse_int(plus[0].substr(x + 1), t.height) ||
      !parse_int(plus[1], t.hblank) || !parse_int(plus[2], t.vblank) || t.width < 1 || t.height < 1)
    throw Error(usage, Error::kUsage);
  return t;
}

VideoTiming back_to_back_timing() {
  VideoTiming t;
  t.name = "back-to-back";
  return t;
}

double ReadyPattern::duty() const {
  switch (kind) {
    case kAlways:
      return 1.0;
    case kRandom:
      return probability;
    case kPeriodic:
      return static_cast<double>(on) / static_cast<double>(on + off);
  }
  return 1.0;
}

ReadyPattern parse_ready_pattern(const std::string& spec) {
  const std::string usage =
      "--out-ready: expected always, random:P[:SEED] (0 < P <= 1) or "
      "periodic:ON:OFF[:PHASE], got '" +
      spec + "'";
  ReadyPattern p;
  const std::vector<std::string> f = split(spec, ':');
  if (f.empty()) throw Error(usage, Error::kUsage);
  if (f[0] == "always" && f.size() == 1) return p;
  if (f[0] == "random" && (f.size() == 2 || f.size() == 3)) {
    p.kind = ReadyPattern::kRandom;
    char* end = nullptr;
    p.probability = std::strtod(f[1].c_str(), &end);
    if (f[1].empty() || *end != '\0' || !(p.probability > 0.0 && p.probability <= 1.0))
      throw Error(usage, Error::kUsage);
    int seed = 1;
    if (f.size() == 3 && !parse_int(f[2], seed)) throw Error(usage, Error::kUsage);
    p.seed = static_cast<std::uint32_t>(seed);
    return p;
  }
  if (f[0] == "periodic" && (f.size() == 3 || f.size() == 4)) {
    p.kind = ReadyPattern::kPeriodic;
    if (!parse_int(f[1], p.on) || !parse_int(f[2], p.off) || p.on < 1)
      throw Error(usage, Error::kUsage);
    if (f.size() == 4 && !parse_int(f[3], p.phase)) throw Error(usage, Error::kUsage);
    return p;
  }
  throw Error(usage, Error::kUsage);
}

std::string ready_pattern_name(const ReadyPattern& p) {
  char buf[96];
  switch (p.kind) {
    case ReadyPattern::kAlways:
      return "always";
    case ReadyPattern::kRandom:
      std::snprintf(buf, sizeof buf, "random:%g:%u", p.probability, p.seed);
      return buf;
    case ReadyPattern::kPeriodic:
      std::snprintf(buf, sizeof buf, "periodic:%d:%d:%d", p.on, p.off, p.phase);
      return buf;
  }
  return "?";
}

}  // namespace rtl
}  // namespace ldc

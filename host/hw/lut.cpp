// SPDX-License-Identifier: Apache-2.0
// Full-LUT quantization with the two presets' documented rounding rules.
#include "host/hw/lut.h"

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <limits>

#include "hls/ldc_config.h"
#include "host/util/bits.h"
#include "host/util/error.h"

namespace ldc {

Preset preset_from_name(const std::string& name) {
  return enum_from_name(kPresetNames, name, "precision preset");
}

std::string preset_name(Preset p) {
  return enum_name(kPresetNames, p);
}

namespace {
template <class Precision>
LutFormatInfo info_of(Preset p) {
  using F = hw::LutFormat<Precision>;
  LutFormatInfo i;
  i.preset = p;
  i.int_bits = F::kIntBits;
  i.frac_bits = F::kFracBits;
  i.weight_bits = F::kWeightBits;
  i.coord_bits = F::kCoordBits;
  i.word_bits = F::kWordBits;
  i.outside_raw = F::kOutsideRaw;
  return i;
}

// Round half to even of a double that is an exact multiple of 2^-k (k small): std::nearbyint in
// the default FE_TONEAREST mode, which the process never changes.
std::int64_t round_half_even(double v) {
  return static_cast<std::int64_t>(std::nearbyint(v));
}

std::int64_t floor_div_pow2(std::int64_t raw, int f) {
  return raw >= 0 ? (raw >> f) : -((-raw + (std::int64_t{1} << f) - 1) >> f);
}
}  // namespace

LutFormatInfo lut_format(Preset p, int int_bits) {
  LutFormatInfo i =
      p == Preset::kOpenCV ? info_of<hw::PrecisionOpenCV>(p) : info_of<hw::PrecisionDefault>(p);
  if (int_bits == i.int_bits) return i;
  if (int_bits < hw::kLutCoordIntBits || int_bits > hw::clog2(kHostMaxDim) + 1)
    throw Error("LUT coordinate integer bits " + std::to_string(int_bits) + " outside " +
                    std::to_string(hw::kLutCoordIntBits) + ".." +
                    std::to_string(hw::clog2(kHostMaxDim) + 1),
                Error::kInput);
  i.int_bits = int_bits;
  i.coord_bits = int_bits + i.frac_bits;
  i.word_bits = 2 * i.coord_bits;
  i.outside_raw = -(std::int64_t{1} << (i.coord_bits - 1));
  return i;
}

int lut_int_bits_for(int src_w, int src_h) {
  const int side = std::max(src_w, src_h);
  return std::max(hw::kLutCoordIntBits, hw::clog2(side) + 1);
}

QuantizedLut quantize_map(const DenseMap& map, Preset preset, int src_w, int src_h) {
  if (map.x.size() != map.y.size() ||
      map.x.size() != static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height))
    throw Error(
        "map size mismatch (" + std::to_string(map.width) + "x" + std::to_string(map.height) + ")",
        Error::kInput);
  if (std::fegetround() != FE_TONEAREST) throw Error("floating-point rounding mode changed");
  QuantizedLut lut;
  lut.width = map.width;
  lut.height = map.height;
  lut.format = lut_format(preset, lut_int_bits_for(src_w, src_h));
  const int f = lut.format.frac_bits;
  const double scale = std::ldexp(1.0, f);
  const std::int64_t max_raw = (std::int64_t{1} << (lut.format.coord_bits - 1)) - 1;
  const std::int64_t min_raw = lut.format.outside_raw;
  lut.x.resize(map.x.size());
  lut.y.resize(map.y.size());
  for (std::size_t i = 0; i < map.x.size(); ++i) {
    std::int64_t rx = min_raw, ry = min_raw;
    bool ok = map.valid(i);
    if (ok) {
      double qx, qy;
      if (preset == Preset::kOpenCV) {
        // cv::convertMaps: float map, then cvRound(x * INTER_TAB_SIZE) (ties to even).
        qx = static_cast<double>(static_cast<float>(map.x[i])) * scale;
        qy = static_cast<double>(static_cast<float>(map.y[i])) * scale;
        ok = std::fabs(qx) < 1e15 && std::fabs(qy) < 1e15;
        if (ok) {
          rx = round_half_even(qx);
          ry = round_half_even(qy);
        }
      } else {
        qx = map.x[i] * scale;
        qy = map.y[i] * scale;
        ok = std::fabs(qx) < 1e15 && std::fabs(qy) < 1e15;
        if (ok) {
          rx = static_cast<std::int64_t>(std::floor(qx + 0.5));
          ry = static_cast<std::int64_t>(std::floor(qy + 0.5));
        }
      }
    }
    if (ok) {
      const std::int64_t x0 = floor_div_pow2(rx, f);
      const std::int64_t y0 = floor_div_pow2(ry, f);
      // Wholly outside (no tap inside) or not representable: the outside code.
      ok = x0 >= -1 && x0 < src_w && y0 >= -1 && y0 < src_h && rx <= max_raw && ry <= max_raw &&
           rx > min_raw && ry > min_raw;
    }
    lut.x[i] = ok ? rx : min_raw;
    lut.y[i] = ok ? ry : min_raw;
  }
  return lut;
}

DenseMap lut_values(const QuantizedLut& lut) {
  DenseMap m(lut.width, lut.height);
  const double inv = std::ldexp(1.0, -lut.format.frac_bits);
  for (std::size_t i = 0; i < lut.size(); ++i) {
    m.x[i] = static_cast<double>(lut.x[i]) * inv;
    m.y[i] = static_cast<double>(lut.y[i]) * inv;
  }
  return m;
}

DenseMap lut_to_map(const QuantizedLut& lut) {
  DenseMap m = lut_values(lut);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < lut.size(); ++i)
    if (lut.x[i] == lut.format.outside_raw || lut.y[i] == lut.format.outside_raw)
      m.x[i] = m.y[i] = nan;
  return m;
}

std::vector<std::uint64_t> lut_words(const QuantizedLut& lut) {
  const int b = lut.format.coord_bits;
  const std::uint64_t mask = (std::uint64_t{1} << b) - 1;
  std::vector<std::uint64_t> words(lut.size());
  for (std::size_t i = 0; i < lut.size(); ++i)
    words[i] = (static_cast<std::uint64_t>(lut.x[i]) & mask) |
               ((static_cast<std::uint64_t>(lut.y[i]) & mask) << b);
  return words;
}

QuantizedLut lut_from_words(const std::vector<std::uint64_t>& words, int width, int height,
                            Preset preset, int int_bits) {
  QuantizedLut lut;
  lut.width = width;
  lut.height = height;
  lut.format = lut_format(preset, int_bits);
  if (words.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw Error("LUT has " + std::to_string(words.size()) + " words, expected " +
                    std::to_string(width) + "x" + std::to_string(height),
                Error::kInput);
  const int b = lut.format.coord_bits;
  auto sext = [b](std::uint64_t v) { return sign_extend(v, b); };
  lut.x.resize(words.size());
  lut.y.resize(words.size());
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (b * 2 < 64 && (words[i] >> (2 * b)) != 0)
      throw Error(
          "LUT word " + std::to_string(i) + " has bits above bit " + std::to_string(2 * b - 1),
          Error::kInput);
    lut.x[i] = sext(words[i]);
    lut.y[i] = sext(words[i] >> b);
  }
  return lut;
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Full-LUT coordinate generation: exact double map -> fixed-point LUT words of a precision preset.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hls/ldc_config.h"
#include "host/lens/dense_map.h"
#include "host/util/enum_names.h"

namespace ldc {

/// The two precision presets of hls/ldc_config.h.
enum class Preset { kDefault, kOpenCV };
/// The spelling of each preset (core.json, the CLI).
inline constexpr EnumNames<Preset, 2> kPresetNames{
    {{Preset::kDefault, "default"}, {Preset::kOpenCV, "opencv"}}};
Preset preset_from_name(const std::string& name);  ///< "default" | "opencv"; ldc::Error otherwise
std::string preset_name(Preset p);

/// Word lengths of a preset, read from hw::LutFormat (the one source of truth).
struct LutFormatInfo {
  Preset preset = Preset::kDefault;
  int int_bits = 0;              ///< I: signed integer bits of a coordinate
  int frac_bits = 0;             ///< F: fractional bits of a coordinate
  int weight_bits = 0;           ///< B: interpolation weight fraction bits
  int coord_bits = 0;            ///< I + F
  int word_bits = 0;             ///< 2 (I + F): one LUT word
  std::int64_t outside_raw = 0;  ///< the "far outside" code, -2^(I+F-1)
};
/// The preset's format. int_bits = hw::kLutCoordIntBits is the synthesized core's; the host
/// models take wider coordinates for frames beyond hw::kMaxWidth/kMaxHeight (lut_int_bits_for).
LutFormatInfo lut_format(Preset p, int int_bits = hw::kLutCoordIntBits);

/// Largest frame side every host model accepts (the fast engine, lut cores; issue 13).
constexpr int kHostMaxDim = 8192;
/// Coordinate integer bits for a src_w x src_h source: the compiled hw::kLutCoordIntBits for
/// every frame the synthesized core holds, one more per doubling beyond (14 at 8192).
int lut_int_bits_for(int src_w, int src_h);

/// Raw fixed-point LUT: value = raw / 2^F. Row-major, width x height output pixels.
struct QuantizedLut {
  int width = 0, height = 0;
  LutFormatInfo format;
  std::vector<std::int64_t> x, y;
  std::size_t size() const { return x.size(); }
};

/// Quantizes an exact map for a src_w x src_h source (format lut_format(preset,
/// lut_int_bits_for(src_w, src_h))).
///  - default preset: raw = floor(v * 2^F + 0.5) (round half up) from the double value;
///  - opencv preset: exactly what cv::convertMaps does to a CV_32FC1 map: v is first rounded to
///    float, then raw = cvRound(float(v) * 32), i.e. round half to even;
///  - a position whose 2x2 window lies wholly outside the source after quantization (floor(x)
///    < -1 or >= W, same for y), or a NaN entry, is encoded as outside_raw in both coordinates.
QuantizedLut quantize_map(const DenseMap& map, Preset preset, int src_w, int src_h);

/// The exact value of every fixed-point coordinate (raw / 2^F), as doubles; outside_raw entries
/// keep their numeric value (-2^(I-1)). This is what `ldc coords` writes.
DenseMap lut_values(const QuantizedLut& lut);

/// As lut_values, but outside codes become NaN (for error statistics against the exact map).
DenseMap lut_to_map(const QuantizedLut& lut);

/// Packs x into bits [I+F-1:0] and y into [2(I+F)-1:I+F] (two's complement), as hw::LutFormat.
std::vector<std::uint64_t> lut_words(const QuantizedLut& lut);
/// Inverse of lut_words.
QuantizedLut lut_from_words(const std::vector<std::uint64_t>& words, int width, int height,
                            Preset preset, int int_bits = hw::kLutCoordIntBits);

}  // namespace ldc

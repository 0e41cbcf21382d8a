// SPDX-License-Identifier: Apache-2.0
// `ldc tone`: a tone curve (Cho's operator from an image or a statistics file, or a standard
// curve) written as a ROM in every format, with a plot, the statistics and NIQ before/after.
#pragma once

#include <string>
#include <vector>

#include "host/analysis/niq.h"

namespace ldc {

struct ToneRomRequest {
  std::string image;       ///< image to measure (one of image / stats_json for cho)
  std::string stats_json;  ///< statistics file (the stats.json this flow writes)
  std::string method = "cho";
  int in_bits = 8, out_bits = 8;
  std::string out_dir;
};

struct ToneRomResult {
  ToneCurve curve;
  std::vector<std::string> files;  ///< written, in manifest order
  std::string summary;             ///< human-readable NIQ before / after
};

/// Stats file: {"format": "ldc-tone-stats", "version": 1, "bits", "pixels", "histogram",
/// "sum_luma10", "min_luma10", "max_luma10", "blocks": [{"size", "contrast_sum10", "count"}]}.
std::string luma_stats_to_json(const LumaStats& s);
/// ldc::Error (kInput) naming `path` on a bad format, version or histogram size.
LumaStats luma_stats_from_json(const std::string& text, const std::string& path);

/// Writes tone.{mem,coe,mif,h,bin}, tone_curve.png, niq.json (image only), stats.json (image
/// only) and manifest.json (SHA-256 of each) into out_dir. ldc::Error on bad input.
ToneRomResult write_tone_rom(const ToneRomRequest& req);

}  // namespace ldc

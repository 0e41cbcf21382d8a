// SPDX-License-Identifier: Apache-2.0
// Cho's image-quality descriptors (NLD, NCD), luma statistics on the hardware's integer scale,
// gamma test images and the tone curves (Cho's tan/cube-root operator, gamma, sRGB, BT.709).
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ldc {

/// Block sizes of the hardware statistics block, in register order.
constexpr std::array<int, 3> kNiqBlockSizes = {4, 8, 16};

/// 10·Y on the exact integer scale of eq. 2.21: 10·Y = 3R + 6G + B for a 3-channel image (OpenCV
/// order: channel 0 = B, 1 = G, 2 = R), 10·p for a mono image (mono is its own luma).
/// Source CV_8UC1/CV_8UC3/CV_16UC1/CV_16UC3; result CV_32SC1. ldc::Error for other types.
cv::Mat luma10(const cv::Mat& image);

/// The luma code of a 10·Y value: round half up of Y, floor((10·Y + 5) / 10), in [0, L].
inline int luma_code(int luma10_value) {
  return (luma10_value + 5) / 10;
}

/// Per-frame statistics exactly as the hardware statistics block produces them (integers only).
struct LumaStats {
  int bits = 8;                          ///< sample bits; L = 2^bits - 1
  std::uint64_t pixels = 0;              ///< N
  std::vector<std::uint32_t> histogram;  ///< 2^bits bins of luma_code
  std::uint64_t sum_luma10 = 0;          ///< Σ 10·Y
  int min_luma10 = 0, max_luma10 = 0;    ///< frame min / max of 10·Y
  /// For kNiqBlockSizes[i]: Σ over complete blocks of (max − min) of 10·Y, and the block count.
  std::array<std::uint64_t, 3> block_contrast_sum10{};
  std::array<std::uint32_t, 3> block_count{};
  int max_code() const { return (1 << bits) - 1; }
};

/// Statistics of an image whose samples have `bits` bits (1..16). Computed with a direct
/// per-block scan (the independent oracle the streaming hardware block is compared against).
/// ldc::Error if a sample exceeds 2^bits − 1, bits is out of range or the type is unsupported.
LumaStats luma_stats(const cv::Mat& image, int bits);

/// NLD (eq. 2.16–2.17): mean luma / L = Σ10·Y / (10·L·N).
double nld(const LumaStats& s);

/// NCD (eq. 2.18–2.19) for block size 4, 8 or 16 (from the registers), or 0 for "global" (the
/// whole frame as one block: (max − min) / L). NaN if the frame holds no complete block.
double ncd(const LumaStats& s, int block);

/// NCD of an image for any block size B >= 1 (blocks tile from the top-left; partial blocks at
/// the right and bottom edges are dropped), or B = 0 for global. NaN if no complete block.
double ncd_image(const cv::Mat& image, int bits, int block);

/// Gamma test image (the chapter's Tables 2.5/2.6): out = round(L·(in/L)^γ), round half up,
/// per sample, same type. γ > 0, else ldc::Error(kUsage).
cv::Mat gamma_image(const cv::Mat& image, int bits, double gamma);

/// Eq. 2.21 luma image: round(0.3R + 0.6G + 0.1B) = luma_code(3R + 6G + B), same depth, 1 channel.
cv::Mat luma_image(const cv::Mat& image);

/// One NIQ row: the chapter's table cell for (gamma, block).
struct NiqRow {
  double gamma = 1.0;
  std::string block;  ///< "global", "4", "8", "16" (or any other size for ncd_image)
  double nld = 0.0, ncd = 0.0;
};

/// The chapter's Tables 2.5/2.6: for every gamma and block (0 = global), the NIQ of
/// gamma_image(luma_image(image), bits, gamma). Rows ordered by gamma, then block.
std::vector<NiqRow> niq_table(const cv::Mat& image, int bits, const std::vector<double>& gammas,
                              const std::vector<int>& blocks);

/// The table's image preparation: cv::resize with INTER_AREA to width x height (unchanged if
/// width = 0), then the eq. 2.21 luma image.
cv::Mat niq_prepare(const cv::Mat& image, int width, int height);

/// Tone curve: table[k] for input code k in [0, 2^in_bits − 1], values in [0, 2^out_bits − 1].
struct ToneCurve {
  std::string method;  ///< "cho", "gamma:G", "srgb", "bt709"
  int in_bits = 8, out_bits = 8;
  std::vector<std::uint16_t> table;
  double cf = 0.0;                   ///< Cho only: the chosen compression factor
  int min_level = 0, max_level = 0;  ///< Cho only: the histogram's Min and Max
};

/// Cho's tone operator (section 2.2.2, eq. 2.24; the interpretation is in docs/tone.md) from a
/// luma histogram of 2^in_bits bins. An empty histogram is ldc::Error(kInput).
ToneCurve cho_tone_curve(const std::vector<std::uint32_t>& histogram, int in_bits, int out_bits);

/// "gamma:G" (out = round(Lo·(in/Li)^G)), "srgb" (IEC 61966-2-1 encoding), "bt709" (Rec. 709
/// OETF) or "cho" (needs a histogram: use cho_tone_curve). ldc::Error(kUsage) for a bad method
/// or bit width (in 8..16, out 8..16).
ToneCurve standard_tone_curve(const std::string& method, int in_bits, int out_bits);

/// Applies a curve to every sample (RGB: every channel). Samples above 2^in_bits − 1: ldc::Error.
cv::Mat apply_tone_curve(const cv::Mat& image, const ToneCurve& curve);

}  // namespace ldc

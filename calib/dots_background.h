// SPDX-License-Identifier: Apache-2.0
// Background of a dot-target image (closing/opening + low-pass on a reduced copy), the contrast
// of each pixel against it, the polarity of the dots and Otsu's threshold.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "host/util/enum_names.h"

namespace ldc {

/// Which way the dots differ from the background.
enum class DotPolarity { kAuto, kDark, kBright };
/// The CLI and JSON spelling of each polarity.
inline constexpr EnumNames<DotPolarity, 3> kDotPolarityNames{
    {{DotPolarity::kAuto, "auto"}, {DotPolarity::kDark, "dark"}, {DotPolarity::kBright, "bright"}}};
/// "auto" / "dark" / "bright".
std::string dot_polarity_name(DotPolarity polarity);
/// Inverse of dot_polarity_name; ldc::Error(kUsage) otherwise.
DotPolarity dot_polarity_from_name(const std::string& name);

/// How a background is estimated: optionally a grey closing (dark dots) or opening (bright dots)
/// that erases the dots, then a Gaussian low-pass; both on a copy reduced by an integer factor.
struct BackgroundSpec {
  int factor = 1;       ///< reduction factor (exact integer area averaging)
  int closing = 0;      ///< closing/opening square size in reduced px; 0 = none
  double sigma = 20.0;  ///< Gaussian sigma, full-resolution px
  DotPolarity polarity = DotPolarity::kDark;  ///< which way the closing goes (kAuto = none)

  /// A plain low-pass of sigma `sigma` (factor about sigma / 4, no closing).
  static BackgroundSpec low_pass(double sigma);
  /// Follows illumination at the scale of the dot pitch: closing a little larger than the dot
  /// diameter, then a low-pass of half a pitch.
  static BackgroundSpec dot_scale(double dot_diameter, double pitch, DotPolarity polarity);
};

/// Smooth background of an image, stored reduced and looked up bilinearly at full resolution.
/// Never holds a full-resolution copy (large fresh buffers cost more than the arithmetic).
class Background {
 public:
  /// `gray`: one channel, 8-bit, 16-bit or float.
  Background(const cv::Mat& gray, const BackgroundSpec& spec);
  /// Background at full-resolution row `y`, all columns, into out[0 .. width).
  void row(int y, float* out) const;
  /// Background at one full-resolution pixel.
  double at(double x, double y) const;
  /// 99th percentile of the background (the bright level the valid fraction refers to).
  double bright() const { return bright_; }

 private:
  cv::Mat small_;  ///< CV_32F, reduced
  int factor_ = 1;
  int width_ = 0, height_ = 0;
  double bright_ = 0;
  std::vector<int> col_index_;     ///< per full-res column: left reduced column
  std::vector<float> col_weight_;  ///< per full-res column: weight of the right reduced column
};

/// Bins of RatioHistogram over gray / background in [0, kRatioMax).
constexpr int kRatioBins = 512;
constexpr double kRatioMax = 2.0;

/// Histogram of gray / background (kRatioBins bins over [0, kRatioMax)).
struct RatioHistogram {
  std::vector<double> bins = std::vector<double>(kRatioBins, 0.0);
  double valid = 0;    ///< sampled pixels where the background is at least the floor
  double sampled = 0;  ///< pixels sampled
};

/// Histogram of gray / background, every `step`-th pixel in both directions, where the
/// background is at least `floor_value`. `gray`: one channel, 8-bit, 16-bit or float.
RatioHistogram ratio_histogram(const cv::Mat& gray, const Background& bg, double floor_value,
                               int step);

/// The polarity the ratio histogram shows: dark dots put a tail below the background level,
/// bright dots above it (ties, e.g. a blank image, count as dark).
DotPolarity polarity_from(const RatioHistogram& histogram);

/// Contrast histogram (256 bins over [0, 1], dots positive) from the ratio histogram.
std::vector<double> contrast_histogram(const RatioHistogram& histogram, DotPolarity polarity);

/// Pixel contrast (dots positive) of value g on background b.
inline double contrast_of(double g, double b, DotPolarity polarity) {
  return polarity == DotPolarity::kDark ? 1.0 - g / b : g / b - 1.0;
}

/// Contrast image of `gray`: |1 - gray / background| with the sign chosen by `polarity` (dots
/// positive), clamped to [0, 1], 0 where the background is below valid_background_fraction of
/// its bright level. Full resolution, CV_32F: for inspection and tests (detect_dots works on the
/// fly without it). With kAuto the polarity is chosen from the tails of gray / background and
/// stored in `resolved`.
cv::Mat normalize_background(const cv::Mat& gray, const BackgroundSpec& spec, DotPolarity polarity,
                             double valid_background_fraction, DotPolarity* resolved = nullptr);

/// Otsu's threshold of a histogram whose bin b covers values around (b + 0.5) * bin_width;
/// returns a value between bins (bin_width * boundary). 0 for an empty histogram.
double otsu_threshold(const std::vector<double>& histogram, double bin_width);

}  // namespace ldc

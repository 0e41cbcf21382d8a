// SPDX-License-Identifier: Apache-2.0
// Dot-target detection: background normalization, binarization, dot selection, sub-pixel centroids.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ldc {

/// Which way the dots differ from the background.
enum class DotPolarity { kAuto, kDark, kBright };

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

/// Options of detect_dots. The defaults work on the discorpy sample images without tuning.
struct DotDetectOptions {
  DotPolarity polarity = DotPolarity::kAuto;
  /// Gaussian sigma (px) of a plain low-pass background estimate (one pass). 0 = automatic: a
  /// first pass with a low-pass of 1/40 of the image diagonal (on a half-size copy of images of
  /// 1200 px or more) measures the dots; the second follows the illumination at the scale of the
  /// pitch (BackgroundSpec::dot_scale).
  double background_sigma = 0.0;
  /// Pixels whose background is below this fraction of the bright (99th percentile) background
  /// are not searched (unlit surroundings, vignetted corners).
  double valid_background_fraction = 0.15;
  /// Dots where the background varies by more than this fraction of its value within one dot
  /// size (a shadow or vignetting edge) are dropped: their centroids are biased.
  double max_shading = 0.15;
  /// Contrast threshold in [0, 1]: a pixel belongs to a dot when |1 - image / background| exceeds
  /// it. <= 0 = Otsu's threshold on the contrast of the searched pixels.
  double threshold = 0.0;
  /// A dot's area must lie within [1 - size_ratio, 1 + size_ratio] times the median area of its
  /// neighbours (within 2.5 pitches), and within a factor 4 of the median area of all dots.
  double size_ratio = 0.3;
  /// A dot's fitted-ellipse axis ratio (major / minor, from second moments) must be at most
  /// (1 + axis_ratio) times the median ratio of its neighbours (at least 1).
  double axis_ratio = 0.3;
  /// A dot is misplaced when its nearest neighbour is farther than (1 + pitch_ratio) pitches, or
  /// nearer than (1 - pitch_ratio) pitches (then the worse-shaped dot of the pair goes).
  double pitch_ratio = 0.5;
  /// Components smaller than this (px) are noise and do not count for the median area.
  int min_area = 6;
};

/// One detected dot. Coordinates are pixels, pixel centres at integers (OpenCV convention).
struct Dot {
  double x = 0, y = 0;    ///< intensity-weighted centroid
  double area = 0;        ///< binary area, px
  double axis_ratio = 1;  ///< major / minor axis of the moment ellipse
};

/// Result of detect_dots: the dots and what the detector saw, for messages and reports.
struct DotDetection {
  std::vector<Dot> dots;
  int image_width = 0, image_height = 0;
  DotPolarity polarity = DotPolarity::kDark;  ///< the polarity used (resolved when kAuto)
  BackgroundSpec background;                  ///< background estimate of the final pass
  double threshold = 0;                       ///< contrast threshold used
  bool otsu = true;                           ///< threshold came from Otsu
  double valid_fraction = 0;                  ///< fraction of the image that was searched
  double median_area = 0;                     ///< median dot area, px
  double pitch = 0;                           ///< median nearest-neighbour distance, px
  int components = 0;                         ///< connected components above the threshold
  int rejected_border = 0;                    ///< touching the image or the unlit region, or shaded
  int rejected_size = 0;                      ///< area outside the size window (or below min_area)
  int rejected_shape = 0;                     ///< axis ratio too large
  int rejected_misplaced = 0;                 ///< nearest-neighbour distance off the pitch
  /// One line for error messages: where the detector looked and with which threshold.
  std::string describe() const;
};

/// Uniform-grid spatial index of points for neighbour queries (dot grids are nearly uniform, so a
/// cell of about one pitch holds about one point).
class PointIndex {
 public:
  /// Indexes `points` (kept by reference: they must outlive the index) with square cells of
  /// `cell` px (> 0).
  PointIndex(const std::vector<cv::Point2d>& points, double cell);
  /// Index of the point nearest `p` within `radius`, excluding `exclude`; -1 if none.
  int nearest(const cv::Point2d& p, double radius, int exclude = -1) const;
  /// Indices of all points within `radius` of `p`.
  std::vector<int> within(const cv::Point2d& p, double radius) const;
  /// Calls fn(index) for every point within `radius` of `p` (no allocation).
  template <typename Fn>
  void for_each_within(const cv::Point2d& p, double radius, Fn&& fn) const;

 private:
  const std::vector<cv::Point2d>& points_;
  double cell_;
  double x0_ = 0, y0_ = 0;
  int cols_ = 0, rows_ = 0;
  std::vector<int> start_;  ///< CSR: cell k holds order_[start_[k] .. start_[k + 1])
  std::vector<int> order_;
};

template <typename Fn>
void PointIndex::for_each_within(const cv::Point2d& p, double radius, Fn&& fn) const {
  if (order_.empty()) return;
  const int cx0 = std::max(0, static_cast<int>(std::floor((p.x - radius - x0_) / cell_)));
  const int cy0 = std::max(0, static_cast<int>(std::floor((p.y - radius - y0_) / cell_)));
  const int cx1 = std::min(cols_ - 1, static_cast<int>(std::floor((p.x + radius - x0_) / cell_)));
  const int cy1 = std::min(rows_ - 1, static_cast<int>(std::floor((p.y + radius - y0_) / cell_)));
  const double r2 = radius * radius;
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      const auto k = static_cast<std::size_t>(cy * cols_ + cx);
      for (int j = start_[k]; j < start_[k + 1]; ++j) {
        const int i = order_[static_cast<std::size_t>(j)];
        const cv::Point2d d = points_[static_cast<std::size_t>(i)] - p;
        if (d.dot(d) <= r2) fn(i);
      }
    }
  }
}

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

/// Median nearest-neighbour distance of the points (0 for fewer than 2 points).
double median_nearest_distance(const std::vector<cv::Point2d>& points);

/// Finds the dots of a dot-pattern image: one channel (three or four are converted to grey), 8-bit,
/// 16-bit or float (other depths are converted to float). Never throws for a poor image: a blank
/// image simply gives no dots (the caller decides).
DotDetection detect_dots(const cv::Mat& gray, const DotDetectOptions& options = {});

/// Centroids of the dots as points.
std::vector<cv::Point2d> dot_points(const DotDetection& detection);

}  // namespace ldc

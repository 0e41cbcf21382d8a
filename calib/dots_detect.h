// SPDX-License-Identifier: Apache-2.0
// Dot-target detection: binarization against the background, dot selection, sub-pixel centroids.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calib/dots_background.h"
#include "calib/point_index.h"

namespace ldc {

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

/// Finds the dots of a dot-pattern image: one channel (three or four are converted to grey), 8-bit,
/// 16-bit or float (other depths are converted to float). Never throws for a poor image: a blank
/// image simply gives no dots (the caller decides).
DotDetection detect_dots(const cv::Mat& gray, const DotDetectOptions& options = {});

/// Centroids of the dots as points.
std::vector<cv::Point2d> dot_points(const DotDetection& detection);

}  // namespace ldc

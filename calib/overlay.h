// SPDX-License-Identifier: Apache-2.0
// Diagnostic overlays: detected points and magnified residual vectors drawn on a view.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "host/util/image_io.h"

namespace ldc {

/// A 1-2-5 series magnification (..., 10, 20, 50, 100, ...) such that the largest residual is
/// drawn at most `target_length_px` long (and at least 1x). Empty or all-zero input gives 1.
double choose_residual_scale(const std::vector<double>& residual_lengths_px,
                             double target_length_px);

/// What to draw on one view.
struct OverlayContent {
  std::vector<cv::Point2d> detected;   ///< detected feature positions (drawn as circles)
  std::vector<cv::Point2d> predicted;  ///< model prediction per feature (empty = no vectors)
  double scale = 1;                    ///< residual magnification; printed on the image
  std::vector<std::string> caption;    ///< text lines printed top-left (scale line is added)
  bool highlight = false;              ///< draw the caption in red (e.g. an outlier view)
};

/// A BGR copy of `image` (grey or colour, 8-bit) with the detected points, a residual vector per
/// point from detected to detected + scale * (predicted - detected), the caption and
/// "residuals x<scale>" printed on it. Sizes of marks and text follow the image size.
cv::Mat draw_residual_overlay(const cv::Mat& image, const OverlayContent& content);

// Images are written with ldc::write_image (host/util/image_io.h): atomic, ldc::Error on failure.

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Single dot-pattern image -> radial lens model (Vo et al., Optics Express 23, 2015): the driver.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "calib/dots_detect.h"
#include "calib/line_grouping.h"
#include "calib/radial_center.h"
#include "calib/radial_fit.h"
#include "host/lens/lens_model.h"

namespace ldc {

/// Everything the calibration can be told. The defaults work on the discorpy sample images.
struct DotsCalibrationOptions {
  DotDetectOptions detect;
  LineGroupingOptions grouping;
  VoFitOptions fit;
  /// Refine the coarse centre by a pattern search on the straightness of the corrected lines.
  /// On by default: on targets rendered through known lenses (test_dots_calibrator,
  /// DotsCalibrator.FamilyOfLensesAndCentres) the coarse (curvature) centre alone is up to a few
  /// px off and its map error several times the fine one's (docs/calib-dots.md). It costs a few
  /// hundred ms on a 5 Mpx target (docs/calib-dots.md, "Speed"). false = the coarse centre only.
  bool fine_center = true;
  FineCenterOptions fine;
  /// Coarse centre: the interpolated zero of the curvature (find_center_coarse, the default) or
  /// discorpy's midpoint of the two lines around its sign change (find_center_coarse_midpoint),
  /// to reproduce discorpy's centre and compare coefficients with it.
  bool discorpy_center = false;
  /// A known centre of distortion (px): no search, the coefficients are fitted around it.
  std::optional<cv::Point2d> center;
  /// After a fit, dots whose corrected residual exceeds max(outlier_sigma x robust sigma of their
  /// family, outlier_min_px) leave their line and the fit is repeated (up to outlier_passes
  /// times). 0 = keep every dot.
  double outlier_sigma = 6.0;
  double outlier_min_px = 0.3;
  int outlier_passes = 2;
  int min_dots = 20;  ///< fewer detected dots is an error
  int min_lines = 5;  ///< fewer lines in either family is an error
};

/// Stage timings, ms.
struct DotsTiming {
  double detect = 0, group = 0, center = 0, fit = 0, total = 0;
};

/// The result: the lens and everything measured on the way (plain data, for reports and tests).
struct DotsCalibration {
  LensModel lens;  ///< kRadial, kUndistortedToDistorted (discorpy "backward")
  DotDetection detection;
  GroupedLines lines;  ///< the grouped distorted dots of the final fit (outliers removed)
  cv::Point2d coarse_center;
  VoRadialFit fit;
  Residuals before;  ///< straightness of the distorted lines
  Residuals after;   ///< straightness of the lines corrected by the backward model
  int outliers_removed = 0;
  RadialMonotonic monotonic;
  DotsTiming timing;
  std::string source;  ///< image path (or a label), for provenance
};

/// Calibrates from one dot-pattern image (8/16-bit, one or three channels). Throws ldc::Error:
/// kInput when too few dots or lines are found (saying how many, where the detector looked and
/// with which threshold); kModel when the centre of distortion falls outside the image or the
/// fitted model is not monotonic over the image (with the largest valid radius).
DotsCalibration calibrate_dots(const cv::Mat& image, const DotsCalibrationOptions& options = {},
                               const std::string& source = "");

/// Reads the image (ldc::Error(kInput) naming it if unreadable) and calibrates.
DotsCalibration calibrate_dots_file(const std::string& path,
                                    const DotsCalibrationOptions& options = {});

/// The options as JSON (the "settings" of reports and provenance).
nlohmann::json dots_options_json(const DotsCalibrationOptions& options);

/// Full report: detection, grouping, centre, coefficients (backward and forward), residuals
/// before/after per family, per line and per dot (radius, residual), timings.
/// Format "ldc-dots-report", version kDotsReportVersion.
nlohmann::json dots_report(const DotsCalibration& calibration,
                           const DotsCalibrationOptions& options);

/// Version of the dots report format.
constexpr int kDotsReportVersion = 1;

}  // namespace ldc

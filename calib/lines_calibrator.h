// SPDX-License-Identifier: Apache-2.0
// Single line-grid image -> radial lens model (S.-B. Cho's template of straight, parallel,
// perpendicular lines): the driver (extraction, initial guess, refinement, outlier passes) and
// its report.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calib/cho_model.h"
#include "calib/line_grouping.h"
#include "calib/line_residuals.h"
#include "calib/lines_extract.h"
#include "calib/lines_fit.h"
#include "host/lens/lens_model.h"

namespace ldc {

/// Everything the line-grid calibration can be told. The defaults work on discorpy's
/// line_pattern_01.jpg and on rendered grids.
struct LinesCalibrationOptions {
  LineExtractOptions extract;
  LinesFitOptions fit;
  /// Initial centre (fixed when !fit.fit_center). Unset: Vo's coarse centre (find_center_coarse)
  /// when it is inside the image, else the image centre.
  std::optional<cv::Point2d> center;
  double base_offset = 0.5;  ///< up/down positions around base points, in pitches
  /// After a fit, points whose corrected straightness residual exceeds max(outlier_sigma x robust
  /// sigma, outlier_min_px) are dropped and the fit is repeated (up to outlier_passes times).
  double outlier_sigma = 6.0;
  double outlier_min_px = 0.3;
  int outlier_passes = 2;
  int min_lines = 3;        ///< fewer lines in either family is an error
  int min_base_points = 8;  ///< objective (b) needs at least this many base points
};

/// Stage timings, ms.
struct LinesTiming {
  double extract = 0, guess = 0, fit = 0, total = 0;
};

/// The result: the lens and everything measured on the way (plain data, for reports and tests).
struct LinesCalibration {
  LensModel lens;             ///< kRadial {1, 0, k1, 0, k2}, kUndistortedToDistorted
  ChoModel model;             ///< the same, as Cho's model
  LineExtraction extraction;  ///< as extracted (before the outlier passes)
  GroupedLines lines;         ///< the points of the final fit
  std::vector<BasePoint> base_points;
  cv::Point2d start_center;         ///< initial centre (coarse / image / user)
  std::string start_center_source;  ///< "coarse", "image" or "user"
  SlopeGuess guess;                 ///< linear initial guess at start_center
  LinesFit fit;
  Residuals before;                ///< straightness of the distorted lines
  Residuals after;                 ///< straightness of the corrected lines (about the centre)
  double straightness_rms = 0;     ///< sqrt(objective (a)) at the final model, px
  ParallelPerpendicular parallel;  ///< objective (b) at the final model
  int outliers_removed = 0;
  MonotonicCheck monotonic{};
  LinesTiming timing;
  std::string source;
};

/// Calibrates from one line-grid image. Throws ldc::Error: kInput when too few lines are found
/// (how many of each family, and the extraction's description); kModel when the centre falls
/// outside the image or the model folds inside it (largest valid radius).
LinesCalibration calibrate_lines(const cv::Mat& image, const LinesCalibrationOptions& options = {},
                                 const std::string& source = "");

/// Reads the image (ldc::Error(kInput) naming it if unreadable) and calibrates.
LinesCalibration calibrate_lines_file(const std::string& path,
                                      const LinesCalibrationOptions& options = {});

/// The options as JSON (the "settings" of reports and provenance).
nlohmann::json lines_options_json(const LinesCalibrationOptions& options);

/// Version of the lines report format.
constexpr int kLinesReportVersion = 1;

/// Full report (format "ldc-lines-report"): extraction, lines, centre, initial guess, refined
/// model, both objectives, residuals before/after per family, per line and per point, timings.
nlohmann::json lines_report(const LinesCalibration& calibration,
                            const LinesCalibrationOptions& options);

}  // namespace ldc

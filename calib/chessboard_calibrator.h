// SPDX-License-Identifier: Apache-2.0
// Multi-view chessboard calibration (OpenCV detection + pinhole/Brown, rational or fisheye fit).
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "host/lens/lens_model.h"
#include "host/util/enum_names.h"

namespace ldc {

/// Model fitted by calibrate_chessboard.
enum class ChessboardModel {
  kBrown,     ///< pinhole + k1, k2, p1, p2, k3 (cv::calibrateCamera, flags 0)
  kRational,  ///< pinhole + k1..k6, p1, p2 (CALIB_RATIONAL_MODEL)
  kFisheye,   ///< cv::fisheye, k1..k4 (CALIB_RECOMPUTE_EXTRINSIC | CALIB_FIX_SKEW)
};
/// "brown", "rational", "fisheye".
inline constexpr EnumNames<ChessboardModel, 3> kChessboardModelNames{
    {{ChessboardModel::kBrown, "brown"},
     {ChessboardModel::kRational, "rational"},
     {ChessboardModel::kFisheye, "fisheye"}}};
std::string chessboard_model_name(ChessboardModel model);
/// Inverse of chessboard_model_name (case ignored); ldc::Error(kUsage) otherwise.
ChessboardModel parse_chessboard_model(const std::string& name);

/// The board: cols x rows *inner* corners (OpenCV's patternSize) and the square side in the
/// user's unit (the unit of the extrinsics; intrinsics do not depend on it).
struct ChessboardPattern {
  int cols = 9;
  int rows = 6;
  double square = 1;
};
/// Parses "9x6" (cols x rows of inner corners); ldc::Error(kUsage) otherwise.
cv::Size parse_pattern_size(const std::string& text);

/// Corner detector. kAuto (default): findChessboardCornersSB to find the board, then
/// cv::cornerSubPix to refine the corners ("sb+subpix"); if SB finds nothing, the classic
/// findChessboardCorners + cornerSubPix ("classic+subpix"). kSectorBased: SB alone with
/// CALIB_CB_ACCURACY ("sb"). kClassic: classic + cornerSubPix only. The cornerSubPix window is
/// 0.4 of the smallest corner spacing (half-size 2..11 px). See docs/calib-chessboard.md for why
/// SB corners are refined.
enum class ChessboardDetector { kAuto, kSectorBased, kClassic };
/// The CLI spelling of each detector.
inline constexpr EnumNames<ChessboardDetector, 3> kChessboardDetectorNames{
    {{ChessboardDetector::kAuto, "auto"},
     {ChessboardDetector::kSectorBased, "sb"},
     {ChessboardDetector::kClassic, "classic"}}};
/// Inverse of "auto" / "sb" / "classic" (case ignored); ldc::Error(kUsage) otherwise.
ChessboardDetector parse_chessboard_detector(const std::string& name);

/// Detection result for one image.
struct ChessboardView {
  std::string source;         ///< file name (or caller's label)
  int width = 0, height = 0;  ///< image size
  bool found = false;
  std::string detector;              ///< "sb+subpix", "classic+subpix", "sb" (empty: not found)
  std::vector<cv::Point2f> corners;  ///< cols*rows corners, row-major, when found
};

/// Detects the board in an 8-bit grey or colour image.
ChessboardView detect_chessboard(const cv::Mat& image, cv::Size pattern, const std::string& source,
                                 ChessboardDetector detector = ChessboardDetector::kAuto);
/// Reads (ldc::Error(kInput) naming an unreadable file) and detects every image.
std::vector<ChessboardView> detect_chessboard_files(
    const std::vector<std::string>& paths, cv::Size pattern,
    ChessboardDetector detector = ChessboardDetector::kAuto);
/// Image files (png, jpg, jpeg, bmp, tif, tiff, pgm, ppm; any case) in `dir`, sorted by name.
/// ldc::Error(kInput) if the folder cannot be read or holds no image.
std::vector<std::string> list_image_files(const std::string& dir);

/// Fit settings.
struct ChessboardOptions {
  ChessboardModel model = ChessboardModel::kBrown;
  bool zero_tangent = false;  ///< brown/rational: CALIB_ZERO_TANGENT_DIST
  bool fix_k3 = false;        ///< brown/rational: CALIB_FIX_K3
  int min_views = 3;          ///< fewer views with a detected board is refused
  /// A view is an outlier when its RMS exceeds max(outlier_factor * median,
  /// median + outlier_mad_k * 1.4826 * MAD) of the per-view RMS values.
  double outlier_factor = 2.0;
  double outlier_mad_k = 3.0;
  bool drop_outliers = false;  ///< re-calibrate once without the flagged views
};

/// OpenCV flags calibrate_chessboard passes for `options` (cv::calibrateCamera flags for
/// brown/rational, cv::fisheye flags for fisheye).
int opencv_calibration_flags(const ChessboardOptions& options);
/// The termination criteria calibrate_chessboard passes to OpenCV.
cv::TermCriteria calibration_criteria();
/// Object points of the board, row-major: (c * square, r * square, 0).
std::vector<cv::Point3f> chessboard_object_points(const ChessboardPattern& pattern);

/// Residuals of one view under the fitted model.
struct ViewResidual {
  std::string source;
  bool used = true;      ///< part of the final fit (false: dropped outlier)
  bool outlier = false;  ///< flagged by the outlier rule
  double rms_px = 0;     ///< RMS reprojection error of this view
  double max_px = 0;     ///< largest reprojection error of this view
  std::vector<cv::Point2d> detected, projected;
  cv::Vec3d rvec, tvec;  ///< board pose (square units)
};

/// Result of calibrate_chessboard.
struct ChessboardCalibration {
  LensModel lens;                      ///< provenance filled (see docs/calib-chessboard.md)
  double rms_px = 0;                   ///< sqrt(sum of squared errors / points), used views
  int flags = 0;                       ///< OpenCV flags used
  double median_view_rms_px = 0;       ///< of the first fit
  double outlier_threshold_px = 0;     ///< of the first fit
  std::vector<ViewResidual> views;     ///< every view with a detected board, input order
  std::vector<std::string> not_found;  ///< sources without a detected board
  double rms_before_drop_px = 0;       ///< rms of the first fit (== rms_px unless dropped)
};

/// Fits the model to every view with a detected board. Refuses (ldc::Error(kInput)) fewer than
/// options.min_views such views, naming how many were found and which sources failed, or views
/// of different sizes; a fit that fails in OpenCV is ldc::Error(kModel).
ChessboardCalibration calibrate_chessboard(const std::vector<ChessboardView>& views,
                                           const ChessboardPattern& pattern,
                                           const ChessboardOptions& options);

/// The per-view residuals and settings as a JSON report ("ldc-chessboard-report", version 1).
nlohmann::json chessboard_report(const ChessboardCalibration& result);

/// Writes one overlay PNG per calibrated view into `dir` (created if needed), named
/// <image stem>_overlay.png: corners and residual vectors, all views at the same magnification,
/// outliers captioned in red. Views are re-read from ViewResidual::source (a path). Returns the
/// files written.
std::vector<std::string> write_chessboard_overlays(const ChessboardCalibration& result,
                                                   const std::string& dir);

}  // namespace ldc

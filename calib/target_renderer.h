// SPDX-License-Identifier: Apache-2.0
// Synthetic calibration targets (dots, chessboard, lines) seen through a lens, with ground truth.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "host/lens/lens_model.h"

namespace ldc {

/// An ideal planar target. Geometry, in three steps (docs/calib-chessboard.md, "Renderer"):
///
///  1. Target coordinates (X, Y), in px of the flat target: feature (c, r), c = 0..cols-1,
///     r = 0..rows-1, sits at X = (c - (cols-1)/2) * pitch_px, Y = (r - (rows-1)/2) * pitch_px,
///     so the feature grid is centred on (0, 0).
///  2. Plane coordinates q = origin + R(angle_rad) * (X, Y) (R rotates +x towards +y, which is
///     clockwise on screen since y points down).
///  3. Undistorted pixel p = H * q (homogeneous; H = `homography`, identity when unset). H puts
///     the target under a perspective pose; make_pose_homography builds it from a camera pose.
///
/// "Undistorted pixel" means the undistorted image of the same camera: p = (fx*xn + cx,
/// fy*yn + cy) for brown/fisheye, p = (xcenter + xn, ycenter + yn) for radial, where (xn, yn) is
/// the normalized point of distort_point/undistort_point.
///
/// Kinds:
///  - kDots: discs of radius feature_px centred on the features.
///  - kChessboard: cols x rows are the *inner* corners (OpenCV's pattern size); the board has
///    (cols+1) x (rows+1) squares of side pitch_px; the square touching the first feature
///    (c = 0, r = 0) on its -X,-Y side is a feature (dark unless bright_features). The region
///    outside the board is background (a white quiet zone unless bright_features).
///  - kLines: cols vertical and rows horizontal lines of width feature_px through the features,
///    each extended by pitch_px / 2 beyond the outermost crossing; features are the crossings.
struct TargetSpec {
  enum Kind { kDots, kChessboard, kLines };
  Kind kind = kChessboard;
  int cols = 9, rows = 6;
  double pitch_px = 40;    ///< feature spacing (square side for chessboard), target px
  double feature_px = 10;  ///< dot radius or line width, target px (unused for chessboard)
  double origin_x = 0;     ///< plane position of the target centre (see step 2)
  double origin_y = 0;
  double angle_rad = 0;          ///< in-plane rotation (see step 2)
  bool bright_features = false;  ///< features bright on a dark background (default: dark on white)
  std::optional<cv::Matx33d> homography;  ///< plane -> undistorted pixel (step 3)
};

/// Rendering quality and degradations. Supersampling is S x S samples per pixel, each sample
/// additionally box-filtered analytically across the nearest edge, so edges are unbiased.
struct RenderOptions {
  int supersample = 4;
  double blur_sigma = 0;      ///< Gaussian blur in distorted px (0 = none), applied after sampling
  double noise_sigma = 0;     ///< additive Gaussian noise, grey levels (0..255 scale)
  std::uint64_t seed = 1;     ///< noise seed; 0 = draw one from std::random_device
  double dark_level = 20;     ///< grey level of dark regions
  double bright_level = 235;  ///< grey level of bright regions
};

/// Renders `spec` as seen through `lens` into a width x height 8-bit single-channel image:
/// every distorted sample position is mapped with undistort_point to the undistorted pixel and
/// then to the target plane (H^-1), where the target is evaluated analytically. Pixel centres
/// are at integer coordinates (OpenCV). Samples where the lens is undefined, or whose ray meets
/// the plane behind the camera, are background. The mapping is evaluated exactly at pixel
/// centres and by a second-order Taylor expansion (from the 3x3 neighbourhood) at the
/// sub-samples; docs/calib-chessboard.md gives the resulting error bound.
/// `seed_used` (optional) receives the noise seed actually used.
/// Throws ldc::Error(kUsage) for non-positive sizes/pitch, supersample outside 1..16, or a
/// singular homography.
cv::Mat render_target(const TargetSpec& spec, const LensModel& lens, int width, int height,
                      const RenderOptions& options, std::uint64_t* seed_used = nullptr);

/// Ground truth: the exact distorted (source-image) pixel of every feature, index r * cols + c
/// (dot centres, chessboard inner corners, line crossings), computed with distort_point.
/// Positions may lie outside the image; a feature the lens cannot map (or behind the camera) is
/// NaN. The matching exact backward map is compute_backward_map(lens, geometry) for the same
/// camera (make_output_geometry(lens, {})).
std::vector<cv::Point2d> target_features_distorted(const TargetSpec& spec, const LensModel& lens);

/// Undistorted pixel of every feature (steps 1-3 only, no lens), index r * cols + c.
std::vector<cv::Point2d> target_features_undistorted(const TargetSpec& spec);

/// Homography for a planar board under a pinhole pose: target point (X, Y) in target px (step 1
/// coordinates with origin = 0, angle = 0) is the 3-D point (X, Y, 0) * metres_per_px in board
/// coordinates, placed by rvec (Rodrigues) and tvec (metres) in the camera frame and projected
/// with `camera` (no distortion). Use with origin = (0, 0), angle = 0; the board's object points
/// for calibration are then ((c - (cols-1)/2) * square, (r - (rows-1)/2) * square, 0).
cv::Matx33d make_pose_homography(const CameraMatrix& camera, const cv::Vec3d& rvec,
                                 const cv::Vec3d& tvec, double metres_per_px);

/// Undistorted pixel coordinates (the space of TargetSpec step 3) of a normalized point, and back.
cv::Point2d normalized_to_undistorted_pixel(const LensModel& lens, double xn, double yn);
cv::Point2d undistorted_pixel_to_normalized(const LensModel& lens, double u, double v);

}  // namespace ldc

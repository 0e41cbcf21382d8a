// SPDX-License-Identifier: Apache-2.0
// Lens models (Brown-Conrady/rational, fisheye, discorpy radial) and their exact point maps.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "host/util/enum_names.h"

namespace ldc {

/// Pinhole intrinsics in pixels (OpenCV's K without skew).
struct CameraMatrix {
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

/// Lens model family. kRadial is discorpy's polynomial radial model.
enum class LensKind { kBrown, kFisheye, kRadial };
/// The JSON spelling of each kind.
inline constexpr EnumNames<LensKind, 3> kLensKindNames{
    {{LensKind::kBrown, "brown"}, {LensKind::kFisheye, "fisheye"}, {LensKind::kRadial, "radial"}}};

/// Which way the model's formula goes. Brown and fisheye are always kUndistortedToDistorted
/// (OpenCV's projection direction). A discorpy "backward" model is kUndistortedToDistorted, a
/// discorpy "forward" model (r_u / r_d = sum k_i r_d^i) is kDistortedToUndistorted.
enum class MapDirection { kUndistortedToDistorted, kDistortedToUndistorted };

/// One lens, in plain data. Only the fields of `kind` are meaningful.
struct LensModel {
  LensKind kind = LensKind::kBrown;
  MapDirection direction = MapDirection::kUndistortedToDistorted;
  int image_width = 0, image_height = 0;  ///< size of the images the model describes (0 = unknown)
  CameraMatrix camera;                    ///< brown, fisheye
  std::array<double, 8> brown{};          ///< k1,k2,p1,p2,k3,k4,k5,k6 (OpenCV order)
  bool rational = false;                  ///< k4..k6 in use (OpenCV CALIB_RATIONAL_MODEL)
  std::array<double, 4> fisheye{};        ///< k1..k4 (cv::fisheye)
  double xcenter = 0, ycenter = 0;        ///< radial: centre of distortion, px
  std::vector<double> radial;             ///< radial: k0..kn; r_d/r_u = sum k_i r_u^i (px) for
                                          ///< kUndistortedToDistorted (discorpy "backward")
  nlohmann::json provenance = nlohmann::json::object();  ///< source file, residuals, settings...
};

/// "brown", "fisheye", "radial" (the JSON spelling).
std::string lens_kind_name(LensKind kind);
/// "undistorted_to_distorted", "distorted_to_undistorted" (the JSON spelling).
std::string map_direction_name(MapDirection direction);
/// One-line human description, e.g. "brown (rational) fx=535.9 ... k1=-0.266 ...", for messages.
std::string describe_lens(const LensModel& lens);

/// Source pixel for an undistorted *normalized* point (x, y) = ((u-cx')/fx', (v-cy')/fy').
/// For kRadial the "normalized" point is in pixels relative to the centre (fx'=fy'=1 convention).
/// Returns false where the model is undefined (e.g. rational denominator <= 0, or a forward
/// radial model whose per-point inversion does not converge).
bool distort_point(const LensModel& lens, double xn, double yn, double* src_x, double* src_y);

/// The inverse (source pixel -> normalized undistorted), by Newton iteration; false if no
/// convergence (or the point lies where the model is undefined).
bool undistort_point(const LensModel& lens, double src_x, double src_y, double* xn, double* yn);

/// Radial profile of the model: the distorted radius as a function of the undistorted radius, in
/// the model's own units (normalized for brown/fisheye, px for radial). The tangential Brown terms
/// (p1, p2) are not part of it. Used for validity checks. Returns false where the model is
/// undefined at that radius (rational denominator <= 0, forward radial inversion fails).
bool radial_profile(const LensModel& lens, double r_undistorted, double* r_distorted);

/// Result of check_monotonic.
struct MonotonicCheck {
  bool ok;                      ///< the model is one-to-one (and defined) up to max_radius_used
  double max_radius_used;       ///< the radius that was checked (= the max_radius argument)
  double largest_valid_radius;  ///< first radius where the model folds or is undefined (or
                                ///< max_radius_used when ok); model's own units
  std::string detail;           ///< human-readable reason when !ok (empty when ok)
};

/// Samples the radial function densely from 0 to max_radius (undistorted radius, in the model's
/// own units: normalized for brown/fisheye, px for radial) and refines the first point where
/// d r_d / d r_u <= 0, the rational denominator reaches 0, or fisheye theta_d stops increasing.
/// For a kDistortedToUndistorted radial model max_radius is still an *undistorted* radius and
/// the check is that r_u(r_d) increases until it reaches max_radius.
MonotonicCheck check_monotonic(const LensModel& lens, double max_radius);

}  // namespace ldc

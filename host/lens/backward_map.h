// SPDX-License-Identifier: Apache-2.0
// Output geometry (size, new camera matrix, alpha) and the exact double-precision backward map.
#pragma once

#include <optional>

#include "host/lens/dense_map.h"
#include "host/lens/lens_model.h"

namespace ldc {

/// The corrected (output) image: its size and the camera matrix that normalizes its pixels.
/// For kRadial the convention is fx = fy = 1 and (cx, cy) = where the centre of distortion lands.
struct OutputGeometry {
  int width = 0, height = 0;
  CameraMatrix camera;
};

/// How the user shapes the output. All unset = same size and camera as the input (cv::undistort).
struct GeometryOptions {
  std::optional<int> width, height;    ///< --out-size WxH (camera kept unless alpha/camera)
  std::optional<CameraMatrix> camera;  ///< explicit new camera matrix
  std::optional<double> alpha;         ///< [0,1], cv::getOptimalNewCameraMatrix meaning
};

/// Resolves the output geometry. Needs lens.image_width/height > 0. Throws ldc::Error(kUsage)
/// for alpha outside [0,1], alpha together with an explicit camera, non-positive sizes.
OutputGeometry make_output_geometry(const LensModel& lens, const GeometryOptions& options);

/// Options of compute_backward_map.
struct MapOptions {
  bool clip_invalid = false;  ///< clip (NaN) instead of refusing a folding model
};

/// For every output pixel the source pixel, in double precision. Checks the model with
/// check_monotonic up to the largest undistorted radius the output uses; a folding or undefined
/// model throws ldc::Error(kModel) naming the model, the largest valid radius and the radius
/// needed, unless options.clip_invalid, in which case pixels beyond the largest valid radius are
/// NaN.
DenseMap compute_backward_map(const LensModel& lens, const OutputGeometry& geometry,
                              const MapOptions& options = {});

/// Largest undistorted radius any output pixel of `geometry` maps to: normalized units for
/// brown/fisheye, px from the centre of distortion for radial (the model's own units).
double max_undistorted_radius(const OutputGeometry& geometry);

}  // namespace ldc

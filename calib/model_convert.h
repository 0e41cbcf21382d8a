// SPDX-License-Identifier: Apache-2.0
// Radial (discorpy) model conversion between the backward and the forward direction.
#pragma once

#include "host/lens/lens_model.h"

namespace ldc {

/// A converted model and how far its backward map is from the original's.
struct ConversionResult {
  LensModel model;              ///< opposite direction, same centre, provenance records the fit
  double max_map_error_px = 0;  ///< max over the output pixels of |map_converted - map_original|
  double rms_map_error_px = 0;  ///< RMS of the same over all output pixels
};

/// Converts a kRadial model to the opposite MapDirection by a least-squares fit of num_coef
/// coefficients (k0..k_{num_coef-1}) on 2000 uniformly spaced radii:
///  - backward (r_d = r_u * sum k_i r_u^i) -> forward (r_u = r_d * sum k'_i r_d^i): minimizes
///    sum (r_d * P'(r_d) - r_u)^2, i.e. the undistorted-side radius error in px;
///  - forward -> backward: minimizes sum (r_u * P'(r_u) - r_d)^2, the distorted-side error.
/// The fit covers every radius the image needs in both directions: the output frame
/// (r_u up to the farthest corner from the centre of a width x height image) and the source
/// frame (r_d up to the same distance, mapped to r_u).
/// The reported errors are measured on the backward maps of both models over a width x height
/// output whose camera puts the centre of distortion at (xcenter, ycenter), in source px. Both
/// models are radial, so the map difference depends only on the radius: it is tabulated with
/// distort_point every 0.05 px of radius and interpolated at every output pixel (a radius where
/// either model is undefined is ldc::Error(kModel)). width/height 0 = lens.image_width/height.
/// Throws ldc::Error(kUsage) for a non-radial lens, num_coef outside 1..12, or no image size;
/// ldc::Error(kModel) if the original model is not monotonic over the needed radii.
ConversionResult convert_radial_direction(const LensModel& lens, int num_coef, int width = 0,
                                          int height = 0);

}  // namespace ldc

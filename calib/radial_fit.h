// SPDX-License-Identifier: Apache-2.0
// Radial model fitting (Vo et al. 2015): backward/forward polynomial for a given centre, the
// corrected lines and their residuals, monotonicity.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calib/line_grouping.h"
#include "calib/line_residuals.h"

namespace ldc {

/// discorpy's polynomial radial model, plain data. Radii are px from the centre of distortion.
/// backward: r_d / r_u = sum_i backward[i] r_u^i (undistorted -> distorted, what a remap needs).
/// forward:  r_u / r_d = sum_i forward[i] r_d^i (distorted -> undistorted, fitted to the backward).
struct VoRadialModel {
  cv::Point2d center;
  std::vector<double> backward;
  std::vector<double> forward;
};

/// r_d for an undistorted radius, by the backward polynomial.
double distort_radius(const std::vector<double>& backward, double r_u);
/// d r_d / d r_u of the backward polynomial.
double distort_radius_slope(const std::vector<double>& backward, double r_u);
/// r_u with distort_radius(backward, r_u) = r_d, by Newton's method from r_u = r_d; false if it
/// does not converge (the model folds before r_d).
bool undistort_radius(const std::vector<double>& backward, double r_d, double* r_u);
/// Undistorted position of a distorted point (absolute px); false where undistort_radius fails.
bool undistort_point(const VoRadialModel& model, const cv::Point2d& distorted,
                     cv::Point2d* undistorted);

/// Parabolas of the lines of one family about `origin` (see Parabola).
std::vector<Parabola> fit_parabolas(const std::vector<GridLine>& lines, bool horizontal,
                                    const cv::Point2d& origin);

/// Options of fit_radial.
struct VoFitOptions {
  int num_coef = 5;          ///< backward coefficients k0..k(num_coef-1)
  int num_forward_coef = 0;  ///< forward coefficients; 0 = num_coef
  /// Model the undistorted lines as the image of a tilted grid (a pencil of lines per family,
  /// projective spacing) instead of parallel, equally spaced lines (Vo et al.'s assumption). The
  /// parallel grid is a special case, so this is the default; false = the original method.
  bool perspective = true;
  /// Re-estimations of the ideal lines from the corrected points after the first fit (0 = the
  /// single linear fit of Vo et al.).
  int refine_iterations = 3;
};

/// The ideal (undistorted) straight lines of one family, relative to the centre: horizontal
/// y' = slope x' + intercept, vertical x' = slope y' + intercept.
struct IdealLine {
  int index = 0;
  double slope = 0, intercept = 0;
};

/// Result of fit_radial.
struct VoRadialFit {
  VoRadialModel model;
  std::vector<IdealLine> horizontal, vertical;  ///< the ideal lines of the last iteration
  int equations = 0;                            ///< least-squares rows of the last fit
  double forward_max_error = 0;  ///< px, forward polynomial vs exact inverse over the image
};

/// Backward coefficients for a fixed centre by linear least squares: every dot's ray from the
/// centre meets its ideal line at the undistorted radius r_u; rows are weighted so the residual
/// is the distance across the line. The ideal lines come first from the intercepts of the lines
/// near the centre (equal spacing, slope of the zero-curvature line), then (refine_iterations)
/// from straight-line fits to the corrected dots, regularized per family (parallel + equally
/// spaced, or with `perspective` a pencil + projective spacing). The scale is fixed so that
/// backward[0] = 1 (the corrected image keeps the scale of the distorted one at the centre).
/// `max_radius` (distorted px, > 0) is the radius the forward fit must cover (the image corner).
/// Throws ldc::Error(kModel) for too few lines or equations.
VoRadialFit fit_radial(const GroupedLines& lines, const cv::Point2d& center, double max_radius,
                       const VoFitOptions& options = {});

/// Per-point straightness residual of each line after correction by `model`, in the layout of the
/// lines' points (NaN where a point cannot be corrected; all NaN for lines of < 2 points).
std::vector<std::vector<double>> corrected_line_residuals(const std::vector<GridLine>& lines,
                                                          bool horizontal,
                                                          const VoRadialModel& model);

/// The lines with every point corrected by the model (points that cannot be undistorted are
/// dropped).
GroupedLines undistort_lines(const GroupedLines& lines, const VoRadialModel& model);

/// Result of check_radial_monotonic.
struct RadialMonotonic {
  bool ok = true;
  double max_radius = 0;            ///< distorted radius that had to be covered, px
  double largest_valid_radius = 0;  ///< distorted radius where the backward model stops increasing
};

/// Checks that r_d(r_u) of the backward model increases until it reaches max_radius (distorted).
RadialMonotonic check_radial_monotonic(const std::vector<double>& backward, double max_radius);

/// Largest distance from `center` to a corner of a width x height image.
double max_corner_radius(const cv::Point2d& center, int width, int height);

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// S.-B. Cho's radial model r_d = r_u (1 + k1 r_u^2 + k2 r_u^4): evaluation, inversion, conversion
// to an ldc lens and the check that it describes a whole image.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "host/lens/lens_model.h"

namespace ldc {

/// Cho's radial model in pixel units: r_d = r_u (1 + k1 r_u^2 + k2 r_u^4), radii measured from
/// the centre of distortion. It maps undistorted to distorted points, i.e. it is the ldc kRadial
/// model {1, 0, k1, 0, k2} with MapDirection::kUndistortedToDistorted (cho_to_lens).
struct ChoModel {
  cv::Point2d center;
  double k1 = 0, k2 = 0;
};

/// r_d for an undistorted radius.
double cho_distort_radius(const ChoModel& model, double r_u);
/// r_u with cho_distort_radius(model, r_u) = r_d, by Newton's method; false if it does not
/// converge or the model folds (d r_d / d r_u <= 0) before r_d.
bool cho_undistort_radius(const ChoModel& model, double r_d, double* r_u);
/// Distorted position of an undistorted point (absolute px).
cv::Point2d cho_distort(const ChoModel& model, const cv::Point2d& undistorted);
/// Undistorted position of a distorted point; false where cho_undistort_radius fails.
bool cho_undistort(const ChoModel& model, const cv::Point2d& distorted, cv::Point2d* undistorted);

/// The model as an ldc lens: kRadial, radial = {1, 0, k1, 0, k2}, kUndistortedToDistorted.
LensModel cho_to_lens(const ChoModel& model, int image_width, int image_height);

/// Smallest undistorted radius where d r_d / d r_u = 1 + 3 k1 r^2 + 5 k2 r^4 reaches 0 (infinity
/// if never).
double cho_fold_radius(double k1, double k2);

/// The inverse of one model with its fold radius precomputed (the objectives invert many points):
/// on [0, fold) r_d(r_u) increases, so a bracketed Newton iteration always converges.
class ChoInverse {
 public:
  explicit ChoInverse(const ChoModel& model);
  /// r_u for r_d; false beyond the fold or if it does not converge.
  bool radius(double r_d, double* r_u) const;
  /// Undistorted position of a distorted point; false where radius() fails.
  bool point(const cv::Point2d& distorted, cv::Point2d* undistorted) const;

 private:
  ChoModel m_;
  double fold_, rd_fold_;
};

/// "centre (x, y), k1 = .., k2 = .." for messages.
std::string describe_cho(const ChoModel& model);

/// Refuses a model that cannot describe a width x height image: the centre outside the image, or
/// a model that folds (not monotonic) before the farthest image corner; the message names
/// `what`, the model and ldc::check_monotonic's largest valid radius. Throws ldc::Error(kModel).
/// Returns the monotonicity check (over the undistorted radius of the farthest corner).
MonotonicCheck check_cho_model(const ChoModel& model, int width, int height,
                               const std::string& what);

}  // namespace ldc

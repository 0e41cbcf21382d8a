// SPDX-License-Identifier: Apache-2.0
// Centre of distortion of grouped lines (Vo et al. 2015): coarse (zero-curvature lines) and fine
// (pattern search on the straightness of the corrected lines).
#pragma once

#include <opencv2/core.hpp>

#include "calib/line_grouping.h"
#include "calib/radial_fit.h"

namespace ldc {

/// Coarse centre of distortion (Vo et al.): the curvature `a` of the lines' parabolas changes
/// sign across the centre; in each family the zero-curvature line (its intercept and slope
/// interpolated linearly in the intercept, from the lines nearest the sign change) passes through
/// it; the centre is where the two zero-curvature lines cross. Needs >= 3 lines per family;
/// throws ldc::Error(kModel) otherwise or when a family's curvature has no usable trend.
cv::Point2d find_center_coarse(const GroupedLines& lines);

/// The coarse centre as discorpy's `find_cod_coarse` defines it (for cross-checking its results):
/// parabolas about the image origin; in each family the first pair of neighbouring lines whose
/// curvatures differ in sign gives the zero-curvature line as the mean of their intercepts and
/// slopes (so it is quantized to about half a line spacing); the centre is where the two cross.
/// Same errors as find_center_coarse, and kModel when a family's curvature never changes sign.
cv::Point2d find_center_coarse_midpoint(const GroupedLines& lines);

/// Options of find_center_fine.
struct FineCenterOptions {
  double radius = 40.0;    ///< search window half-size around the coarse centre, px
  double step = 8.0;       ///< initial pattern-search step, px
  double min_step = 0.25;  ///< stop when the step falls below this, px
};

/// Fine centre: compass search around `start` (step halving from options.step to
/// options.min_step, within options.radius) minimizing the RMS straightness residual of the
/// corrected dots, with a fit_radial (one refinement) at every candidate. Returns the best centre.
cv::Point2d find_center_fine(const GroupedLines& lines, const cv::Point2d& start, double max_radius,
                             const VoFitOptions& fit_options,
                             const FineCenterOptions& options = {});

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Fitting Cho's model to grouped lines: the linear initial guess from tangent slopes, base points,
// the straightness and parallel/perpendicular objectives, and the Nelder-Mead refinement.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calib/cho_model.h"
#include "calib/line_grouping.h"
#include "host/util/enum_names.h"

namespace ldc {

/// Smallest eigenvalue of the symmetric 2x2 matrix [[a, b], [b, c]].
double lambda_min(double a, double b, double c);

/// Result of the linear initial guess.
struct SlopeGuess {
  ChoModel model;                ///< k1, k2 converted to Cho's form about the given centre
  std::vector<double> division;  ///< the correction r_u = r_d (1 + sum_j d_j r_d^(2j)), j = 1..3
  int equations = 0;             ///< tangent-slope equations used
};

/// Linear closed-form initial guess from tangent slopes. Every line's polynomial (lines_extract)
/// gives the tangent slope m at its points. At the point of a distorted line nearest the centre
/// the tangent is parallel to the undistorted line (radial distortion is symmetric about the
/// perpendicular from the centre), so that slope M is the ideal line's. A correction
/// p_u = p_d g(r_d), g = 1 + d1 r_d^2 + d2 r_d^4 + d3 r_d^6, keeps the slope M along the whole
/// line iff (m - M) g + (y - M x) dg/dx = 0 (x, y relative to the centre, dg/dx along the line):
/// one linear equation in (d1, d2, d3) per point. They are solved by least squares over both
/// families and converted to Cho's (k1, k2) by a linear fit of r_d / r_u - 1 = k1 r_u^2 + k2 r_u^4
/// for r_d in [0, max_radius]. Throws ldc::Error(kModel) when the equations are degenerate
/// (fewer than 2 curved lines).
SlopeGuess initial_guess_from_slopes(const GroupedLines& lines, const cv::Point2d& center,
                                     double max_radius);

/// One base point of the parallel/perpendicular objective: the crossing of horizontal line
/// `row` with vertical line `col`, with the positions either side of it on each line
/// ("left/right" on the horizontal line, "up/down" on the vertical line).
struct BasePoint {
  int row = 0, col = 0;
  cv::Point2d base;
  cv::Point2d left, right;
  cv::Point2d up, down;
};

/// Base points of grouped lines: every crossing of a horizontal and a vertical line (found on the
/// lines' polynomials) whose up/down/left/right positions, offset_px away along the running
/// coordinate, lie within both lines' extents.
std::vector<BasePoint> base_points_from_lines(const GroupedLines& lines, double offset_px);

/// Objective (a), the straight-line objective: the sum over lines of the squared distances of the
/// corrected points from their best-fit (total least squares) lines, divided by the number of
/// points and by the squared scale change of the correction (RMS radius corrected / distorted),
/// so that shrinking the image cannot lower it. px^2. `invalid` (optional) counts the points the
/// model cannot correct (they are left out).
double straightness_objective(const GroupedLines& lines, const ChoModel& model,
                              int* invalid = nullptr);

/// Value of objective (b).
struct ParallelPerpendicular {
  double e = 0;  ///< (e1 + e2) / 2
  /// Parallelism: mean over the two families of lambda_min of the mean outer product of the unit
  /// chord directions (= mean sin^2 from the family's direction).
  double e1 = 0;
  double e2 = 0;    ///< perpendicularity: mean over base points of cos^2 between the two chords
  int invalid = 0;  ///< base points the model cannot correct (left out)
};

/// Objective (b), Cho's parallel/perpendicular objective E = (E1 + E2) / 2 on the corrected
/// chords right - left (horizontal line) and down - up (vertical line) of every base point.
ParallelPerpendicular parallel_perpendicular_objective(const std::vector<BasePoint>& points,
                                                       const ChoModel& model);

/// The two refinement objectives.
enum class LinesObjective { kStraightness, kParallelPerpendicular };
/// The CLI and JSON spelling of each objective.
inline constexpr EnumNames<LinesObjective, 2> kLinesObjectiveNames{
    {{LinesObjective::kStraightness, "straight"},
     {LinesObjective::kParallelPerpendicular, "parallel"}}};

/// "straight" / "parallel" (the CLI and JSON spelling); parse_lines_objective throws kUsage.
std::string lines_objective_name(LinesObjective objective);
LinesObjective parse_lines_objective(const std::string& name);

/// Options of the Nelder-Mead refinement (cv::DownhillSolver).
struct LinesFitOptions {
  LinesObjective objective = LinesObjective::kStraightness;
  bool fit_center = true;      ///< refine the centre too (else it stays at the initial one)
  int max_evaluations = 4000;  ///< per Nelder-Mead run
  double tolerance = 1e-10;  ///< simplex size (normalized parameters) and relative objective range
  int restarts = 4;          ///< re-runs from the best point while they still improve it
};

/// Result of fit_cho_model.
struct LinesFit {
  ChoModel initial;                                   ///< where the refinement started
  ChoModel model;                                     ///< the refined model
  double objective_initial = 0, objective_final = 0;  ///< of the chosen objective
  int evaluations = 0;                                ///< objective evaluations over all runs
  int runs = 0;                                       ///< Nelder-Mead runs (1 + restarts used)
};

/// Refines `initial` by Nelder-Mead on the chosen objective: the parameters are k1 R^2, k2 R^4
/// and (with fit_center) the centre offset / R, R = norm_radius (e.g. the half-diagonal), so the
/// simplex is well scaled. `lines` feed objective (a), `base_points` objective (b).
/// Throws ldc::Error(kModel) if the objective cannot be evaluated at the start.
LinesFit fit_cho_model(const GroupedLines& lines, const std::vector<BasePoint>& base_points,
                       const ChoModel& initial, double norm_radius,
                       const LinesFitOptions& options = {});

}  // namespace ldc

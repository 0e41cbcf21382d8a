// SPDX-License-Identifier: Apache-2.0
// Dot grid -> grouped horizontal and vertical lines: slope, tracing, parabola fit, residual dots.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ldc {

/// One grid line: its points in order along the line and its index in its family. Indices
/// increase downwards (horizontal lines) or rightwards (vertical lines) and skip missing lines,
/// so index differences count grid pitches.
struct GridLine {
  int index = 0;
  std::vector<cv::Point2d> points;
};

/// Both line families of a target, plain data (what the model fitting consumes).
struct GroupedLines {
  std::vector<GridLine> horizontal;  ///< sorted by index
  std::vector<GridLine> vertical;    ///< sorted by index
  double hor_slope = 0;              ///< dy/dx of the horizontal lines at the centre of the target
  double ver_slope = 0;              ///< dx/dy of the vertical lines at the centre of the target
  double pitch = 0;                  ///< dot spacing used for tracing, px
};

/// A parabola across one line: horizontal lines y = a x^2 + b x + c, vertical lines
/// x = a y^2 + b y + c, in coordinates relative to an origin (the centre of distortion when
/// fitting the model). `t` is the running coordinate (x for horizontal lines, y for vertical).
struct Parabola {
  double a = 0, b = 0, c = 0;
  double at(double t) const { return (a * t + b) * t + c; }
};

/// Least-squares parabola through `points` relative to `origin` (horizontal: y on x; vertical: x
/// on y). Fewer than 3 points give a straight line (a = 0), one point a constant.
Parabola fit_parabola(const std::vector<cv::Point2d>& points, bool horizontal,
                      const cv::Point2d& origin = {0, 0});

/// Distance of `p` from the parabola, measured across the line (|y - f(x)| for horizontal lines).
double parabola_residual(const Parabola& parabola, const cv::Point2d& p, bool horizontal,
                         const cv::Point2d& origin = {0, 0});

/// Options of group_lines.
struct LineGroupingOptions {
  /// A neighbour is searched within search_ratio pitches of where the line predicts it.
  double search_ratio = 0.3;
  /// Up to this many consecutive missing dots are bridged while tracing a line.
  int max_missing = 6;
  /// Lines with fewer points than accepted_ratio times the longest line of the family are dropped.
  double accepted_ratio = 0.65;
  /// Dots farther than this from their line's parabola are removed (px; <= 0 = keep all).
  double residual_px = 2.5;
};

/// Grid orientation from nearest-neighbour directions of the points in the central part of the
/// target: *hor_slope = dy/dx of the horizontal direction, *ver_slope = dx/dy of the vertical one.
/// Returns false when there are too few neighbour pairs.
bool estimate_slopes(const std::vector<cv::Point2d>& points, double pitch, double* hor_slope,
                     double* ver_slope);

/// Groups dots into horizontal and vertical lines: each line is traced from the dot nearest the
/// middle of the target outwards, neighbour by neighbour (so it follows curved lines), bridging
/// up to max_missing missing dots; short lines are dropped; lines are indexed with gaps for
/// missing lines; dots off their line's parabola are removed (remove_residual_dots).
/// `pitch` <= 0 = median nearest-neighbour distance of the points.
GroupedLines group_lines(const std::vector<cv::Point2d>& points, double pitch,
                         const LineGroupingOptions& options = {});

/// Removes, line by line and worst first, the dots farther than residual_px from the parabola
/// fitted to the remaining dots; lines left with fewer than 3 points are dropped. Returns the
/// number of dots removed.
int remove_residual_dots(std::vector<GridLine>* lines, bool horizontal, double residual_px);

/// Index gaps for a sorted sequence of line positions (e.g. intercepts): the increment from line
/// k-1 to k is the gap divided by the typical local spacing, rounded (at least 1). Element 0 is 0.
std::vector<int> index_lines(const std::vector<double>& positions);

/// "27 horizontal lines (37..40 points), 37 vertical lines (...)", for messages.
std::string describe_lines(const GroupedLines& lines);

}  // namespace ldc

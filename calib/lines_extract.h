// SPDX-License-Identifier: Apache-2.0
// Line-grid image -> sub-pixel points grouped into near-horizontal and near-vertical lines.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calib/line_grouping.h"
#include "host/util/enum_names.h"

namespace ldc {

/// Whether the lines are darker or brighter than the background.
enum class LinePolarity { kAuto, kDark, kBright };
/// The CLI and JSON spelling of each polarity.
inline constexpr EnumNames<LinePolarity, 3> kLinePolarityNames{{{LinePolarity::kAuto, "auto"},
                                                                {LinePolarity::kDark, "dark"},
                                                                {LinePolarity::kBright, "bright"}}};

/// A smooth curve through one line's points: horizontal lines y = f(x), vertical lines x = f(y),
/// f a least-squares polynomial in t = (s - s_mid) / s_half (s = x or y), so it is well
/// conditioned.
struct LinePoly {
  bool horizontal = true;
  double s_mid = 0, s_half = 1;  ///< normalization of the running coordinate
  double s_min = 0, s_max = 0;   ///< extent of the points along the running coordinate
  std::vector<double> coef;      ///< f = sum coef[i] t^i
  /// Across-line coordinate at running coordinate s.
  double at(double s) const;
  /// d(across) / d(running) at s.
  double slope(double s) const;
  /// The point of the curve at running coordinate s, as (x, y).
  cv::Point2d point(double s) const;
};

/// Least-squares polynomial of `degree` (reduced to what the points support) through `points`.
/// Throws ldc::Error(kModel) for fewer than 2 points.
LinePoly fit_line_poly(const std::vector<cv::Point2d>& points, bool horizontal, int degree);

/// Everything the extraction can be told. The defaults work on discorpy's line_pattern_01.jpg and
/// on rendered grids without tuning. Lines must be within about 30 degrees of the image axes.
struct LineExtractOptions {
  LinePolarity polarity = LinePolarity::kAuto;
  double pitch_px = 0;        ///< spacing of the lines; 0 = measured from the image
  double width_px = 0;        ///< line width (full width at half contrast); 0 = measured
  double sigma_px = 0;        ///< scale of the ridge filter; 0 = 0.4 x width (at least 1)
  double along_sigma_px = 0;  ///< smoothing along the line for the sub-pixel centre; 0 = 2 sigma
  double step_px = 0;         ///< spacing of the sampled columns / rows; 0 = pitch / 16 (>= 1)
  double threshold = 0.3;     ///< ridge response, fraction of the typical line's, to accept a point
  /// Points closer than width/2 + crossing_margin x max(sigma, along_sigma) to a crossing line
  /// are skipped (there the other line's edge biases the centre).
  double crossing_margin = 2.5;
  double max_gap = 1.5;  ///< tracing bridges gaps up to this many pitches
  /// Lines shorter than this fraction of their family's longest are dropped.
  double accepted_ratio = 0.5;
  int min_points = 8;        ///< lines with fewer points are dropped
  int poly_degree = 5;       ///< per-line polynomial used to reject outlier points
  double residual_px = 1.0;  ///< points farther than this from their line's polynomial are dropped
};

/// What the extraction found (plain data) plus the measured pattern geometry.
struct LineExtraction {
  GroupedLines lines;                      ///< points in order along each line, indexed with gaps
  std::vector<LinePoly> horizontal_polys;  ///< one per lines.horizontal entry (outliers removed)
  std::vector<LinePoly> vertical_polys;    ///< one per lines.vertical entry
  LinePolarity polarity = LinePolarity::kDark;  ///< the polarity used (never kAuto)
  double pitch_horizontal = 0;  ///< spacing of the horizontal lines (measured down a column), px
  double pitch_vertical = 0;    ///< spacing of the vertical lines, px
  double width = 0;             ///< line width used, px
  double sigma = 0;             ///< ridge-filter scale used, px
  double along_sigma = 0;       ///< smoothing along the lines used, px
  double step = 0;              ///< sample spacing used, px
  int candidates_horizontal = 0, candidates_vertical = 0;  ///< ridge points before tracing
  int chains_horizontal = 0, chains_vertical = 0;          ///< traced chains before filtering
  int dropped_short = 0;                                   ///< chains dropped as too short
  int outliers_removed = 0;         ///< points dropped by the per-line polynomial test
  int width_px = 0, height_px = 0;  ///< image size
  /// One line for error messages: polarity, pitch, width, candidates, chains, lines.
  std::string describe() const;
};

/// Extracts the line points of a grid of thin straight lines seen through a lens (8/16-bit,
/// one or three channels; a binary image of thin lines works too):
///  1. polarity (lines are the minority of pixels) and a global contrast normalization;
///  2. pitch and width from the runs of line pixels down central columns / along central rows;
///  3. local background / contrast normalization (min / max envelopes over 1.25 pitches);
///  4. ridge filters: -d2/dy2 (horizontal lines) and -d2/dx2 (vertical lines) of a Gaussian;
///     the sub-pixel centre is the maximum of the profile across the line, smoothed along it
///     (along_sigma) and evaluated as a continuous sum of Gaussians (no pixel locking);
///  5. every step px a column (row) is scanned for ridge maxima with Gaussian sub-pixel
///     interpolation; points inside the other family's lines (crossings) are skipped;
///  6. tracing: the points of consecutive columns are chained by predicted position, gaps up to
///     max_gap pitches are bridged, collinear chains are merged, short chains are dropped;
///  7. per line a polynomial is fitted and points off it are removed; lines are indexed by their
///     position at the image centre (index_lines).
/// Throws ldc::Error(kInput) when no periodic line pattern is found (saying where it looked).
LineExtraction extract_lines(const cv::Mat& image, const LineExtractOptions& options = {});

/// "dark" / "bright" / "auto".
std::string line_polarity_name(LinePolarity polarity);
/// Inverse of line_polarity_name; ldc::Error(kUsage) otherwise.
LinePolarity line_polarity_from_name(const std::string& name);

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Straightness residuals of grouped lines (how far each point is from its line's straight fit),
// and their JSON form shared by the dots and lines calibration reports.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calib/line_grouping.h"

namespace ldc {

/// "horizontal" / "vertical".
inline const char* family_name(bool horizontal) {
  return horizontal ? "horizontal" : "vertical";
}
/// Coordinate of a centre-relative point along a line of the family (x for horizontal lines).
inline double line_run(const cv::Point2d& v, bool horizontal) {
  return horizontal ? v.x : v.y;
}
/// Coordinate of a centre-relative point across a line of the family (y for horizontal lines).
inline double line_across(const cv::Point2d& v, bool horizontal) {
  return horizontal ? v.y : v.x;
}

/// Summary statistics of residuals, px.
struct ResidualStats {
  int count = 0;
  double max = 0, mean = 0, rms = 0;
};

/// Residuals of one line.
struct LineResidual {
  int index = 0;
  ResidualStats stats;
};

/// One dot's residual and its distance from the centre (radius of the residual plot).
struct PointResidual {
  double radius = 0;
  double residual = 0;
};

/// Straightness residuals of one family.
struct FamilyResiduals {
  ResidualStats all;
  std::vector<LineResidual> lines;
  std::vector<PointResidual> points;
};

/// Straightness residuals of both families.
struct Residuals {
  FamilyResiduals horizontal, vertical;
};

/// Distance of every point from the straight line fitted (least squares) to its line; radius is
/// measured from `center`.
Residuals straightness_residuals(const GroupedLines& lines, const cv::Point2d& center);

/// The residuals as JSON: per family {count, max, mean, rms}; with `detail` also "lines" (index,
/// count, max, mean, rms per line) and "radius_residual" ([radius, residual] per point).
nlohmann::json residuals_json(const Residuals& residuals, bool detail);

/// One-line summary for the terminal: "horizontal max M mean A rms R px (N <unit>) | vertical
/// ..."; max with 3 decimals, mean and rms with `digits`.
std::string describe_residuals(const Residuals& residuals, const char* unit, int digits);

}  // namespace ldc

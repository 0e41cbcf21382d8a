// SPDX-License-Identifier: Apache-2.0
// Uniform-grid spatial index of points (neighbour queries of dot and line grouping).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <opencv2/core.hpp>
#include <vector>

namespace ldc {

/// Uniform-grid spatial index of points for neighbour queries (dot grids are nearly uniform, so a
/// cell of about one pitch holds about one point).
class PointIndex {
 public:
  /// Indexes `points` (kept by reference: they must outlive the index) with square cells of
  /// `cell` px (> 0).
  PointIndex(const std::vector<cv::Point2d>& points, double cell);
  /// Index of the point nearest `p` within `radius`, excluding `exclude`; -1 if none.
  int nearest(const cv::Point2d& p, double radius, int exclude = -1) const;
  /// Indices of all points within `radius` of `p`.
  std::vector<int> within(const cv::Point2d& p, double radius) const;
  /// Calls fn(index) for every point within `radius` of `p` (no allocation).
  template <typename Fn>
  void for_each_within(const cv::Point2d& p, double radius, Fn&& fn) const;

 private:
  const std::vector<cv::Point2d>& points_;
  double cell_;
  double x0_ = 0, y0_ = 0;
  int cols_ = 0, rows_ = 0;
  std::vector<int> start_;  ///< CSR: cell k holds order_[start_[k] .. start_[k + 1])
  std::vector<int> order_;
};

template <typename Fn>
void PointIndex::for_each_within(const cv::Point2d& p, double radius, Fn&& fn) const {
  if (order_.empty()) return;
  const int cx0 = std::max(0, static_cast<int>(std::floor((p.x - radius - x0_) / cell_)));
  const int cy0 = std::max(0, static_cast<int>(std::floor((p.y - radius - y0_) / cell_)));
  const int cx1 = std::min(cols_ - 1, static_cast<int>(std::floor((p.x + radius - x0_) / cell_)));
  const int cy1 = std::min(rows_ - 1, static_cast<int>(std::floor((p.y + radius - y0_) / cell_)));
  const double r2 = radius * radius;
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      const auto k = static_cast<std::size_t>(cy * cols_ + cx);
      for (int j = start_[k]; j < start_[k + 1]; ++j) {
        const int i = order_[static_cast<std::size_t>(j)];
        const cv::Point2d d = points_[static_cast<std::size_t>(i)] - p;
        if (d.dot(d) <= r2) fn(i);
      }
    }
  }
}

/// Median nearest-neighbour distance of the points (0 for fewer than 2 points).
double median_nearest_distance(const std::vector<cv::Point2d>& points);

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Uniform-grid spatial index of points (neighbour queries of dot and line grouping).
#include "calib/point_index.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "host/util/stats.h"

namespace ldc {

PointIndex::PointIndex(const std::vector<cv::Point2d>& points, double cell)
    : points_(points), cell_(cell > 0 ? cell : 1.0) {
  if (points.empty()) {
    start_.assign(1, 0);
    return;
  }
  double x1 = points[0].x, y1 = points[0].y;
  x0_ = x1;
  y0_ = y1;
  for (const auto& p : points) {
    x0_ = std::min(x0_, p.x);
    y0_ = std::min(y0_, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  cols_ = static_cast<int>((x1 - x0_) / cell_) + 1;
  rows_ = static_cast<int>((y1 - y0_) / cell_) + 1;
  const auto ncell = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
  std::vector<int> cell_of(points.size());
  start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int cx = static_cast<int>((points[i].x - x0_) / cell_);
    const int cy = static_cast<int>((points[i].y - y0_) / cell_);
    cell_of[i] = cy * cols_ + cx;
    ++start_[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  for (std::size_t k = 0; k < ncell; ++k) start_[k + 1] += start_[k];
  order_.resize(points.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    order_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of[i])]++)] =
        static_cast<int>(i);
  }
}

std::vector<int> PointIndex::within(const cv::Point2d& p, double radius) const {
  std::vector<int> out;
  for_each_within(p, radius, [&](int i) { out.push_back(i); });
  return out;
}

int PointIndex::nearest(const cv::Point2d& p, double radius, int exclude) const {
  int best = -1;
  double best_d2 = radius * radius;
  for_each_within(p, radius, [&](int i) {
    if (i == exclude) return;
    const cv::Point2d d = points_[static_cast<std::size_t>(i)] - p;
    const double d2 = d.dot(d);
    if (d2 <= best_d2) {
      best_d2 = d2;
      best = i;
    }
  });
  return best;
}

double median_nearest_distance(const std::vector<cv::Point2d>& points) {
  if (points.size() < 2) return 0.0;
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  // A cell of about the mean spacing; the search grows until a neighbour is found.
  const double cell = std::max(
      1.0, std::sqrt((x1 - x0 + 1.0) * (y1 - y0 + 1.0) / static_cast<double>(points.size())));
  const PointIndex index(points, cell);
  std::vector<double> nn;
  nn.reserve(points.size());
  const double limit = std::hypot(x1 - x0, y1 - y0) + 1.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (double r = cell;; r *= 2.0) {
      const int j = index.nearest(points[i], r, static_cast<int>(i));
      if (j >= 0) {
        nn.push_back(cv::norm(points[static_cast<std::size_t>(j)] - points[i]));
        break;
      }
      if (r > limit) break;
    }
  }
  return upper_median(nn);
}

}  // namespace ldc

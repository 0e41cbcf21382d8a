// SPDX-License-Identifier: Apache-2.0
// Tests of calib/line_grouping: parabola fit, slopes, tracing with gaps, indexing, residual dots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "calib/line_grouping.h"
#include "testbench/shared_data.h"

namespace ldc {
namespace {

// A barrel-distorted grid (about 4 % at r = 1000 px) rotated by `angle`: point (r, c) of the
// grid, r = -rows..rows, c = -cols..cols, keyed by (r, c).
std::map<std::pair<int, int>, cv::Point2d> distorted_grid(int rows, int cols, double pitch,
                                                          double angle) {
  std::map<std::pair<int, int>, cv::Point2d> g;
  const cv::Point2d centre(1000.4, 760.8);
  for (int r = -rows; r <= rows; ++r) {
    for (int c = -cols; c <= cols; ++c) {
      const double x = c * pitch, y = r * pitch;
      const cv::Point2d u(std::cos(angle) * x - std::sin(angle) * y,
                          std::sin(angle) * x + std::cos(angle) * y);
      const double rr = std::hypot(u.x, u.y);
      const double f = 1.0 - 1.0e-5 * rr - 3.0e-8 * rr * rr;
      g[{r, c}] = centre + u * f;
    }
  }
  return g;
}

TEST(LineGrouping, ParabolaFitIsExactOnAParabola) {
  std::vector<cv::Point2d> h, v;
  for (int i = -10; i <= 10; ++i) {
    const double t = 37.0 * i;
    h.emplace_back(100 + t, 50 + 2e-5 * t * t - 0.01 * t + 3);  // about origin (100, 50)
    v.emplace_back(-4e-5 * t * t + 0.02 * t - 7, t);
  }
  const Parabola ph = fit_parabola(h, true, {100, 50});
  EXPECT_NEAR(ph.a, 2e-5, 1e-15);
  EXPECT_NEAR(ph.b, -0.01, 1e-12);
  EXPECT_NEAR(ph.c, 3.0, 1e-9);
  const Parabola pv = fit_parabola(v, false);
  EXPECT_NEAR(pv.a, -4e-5, 1e-15);
  EXPECT_NEAR(pv.b, 0.02, 1e-12);
  EXPECT_NEAR(pv.c, -7.0, 1e-9);
  EXPECT_NEAR(parabola_residual(ph, {100, 53.5}, true, {100, 50}), 0.5, 1e-9);
  // Two points: a straight line; one point: a constant.
  const Parabola two = fit_parabola({{0, 1}, {2, 2}}, true);
  EXPECT_EQ(two.a, 0.0);
  EXPECT_NEAR(two.b, 0.5, 1e-12);
  EXPECT_NEAR(fit_parabola({{5, 9}}, true).c, 9.0, 1e-12);
}

TEST(LineGrouping, IndexingCountsMissingLines) {
  EXPECT_EQ(index_lines({0, 30, 60, 120, 150}), (std::vector<int>{0, 1, 2, 4, 5}));
  EXPECT_EQ(index_lines({10, 40, 70, 100}), (std::vector<int>{0, 1, 2, 3}));
  // Spacing shrinking towards the edge (barrel) is not a gap.
  EXPECT_EQ(index_lines({0, 30, 59, 87, 114, 140}), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(index_lines({5}), (std::vector<int>{0}));
}

TEST(LineGrouping, SlopesFromNeighbourDirections) {
  const double angle = 0.02;
  std::vector<cv::Point2d> pts;
  for (const auto& [k, p] : distorted_grid(15, 20, 30, angle)) pts.push_back(p);
  double hs = 0, vs = 0;
  ASSERT_TRUE(estimate_slopes(pts, 30 * 0.98, &hs, &vs));
  EXPECT_NEAR(hs, std::tan(angle), 1e-3);
  EXPECT_NEAR(vs, -std::tan(angle), 1e-3);
  EXPECT_FALSE(estimate_slopes({{0, 0}, {1, 1}}, 1.0, &hs, &vs));
}

TEST(LineGrouping, GroupsADistortedGridWithGapsAndClutter) {
  const unsigned seed = 12345;
  std::printf("seed %u\n", seed);
  std::mt19937 rng(seed);
  auto grid = distorted_grid(20, 26, 30, -0.015);
  // Missing dots: up to 4 in a row on one line, a random 3 %, and the whole grid row r = 5.
  for (int c = 3; c <= 6; ++c) grid.erase({-2, c});
  for (int c = -26; c <= 26; ++c) grid.erase({5, c});
  std::uniform_real_distribution<double> u01(0, 1);
  for (auto it = grid.begin(); it != grid.end();) {
    it = u01(rng) < 0.03 ? grid.erase(it) : std::next(it);
  }
  std::vector<cv::Point2d> pts;
  std::map<std::pair<long, long>, std::pair<int, int>> label;  // rounded position -> (r, c)
  for (const auto& [k, p] : grid) {
    pts.push_back(p);
    label[{std::lround(p.x * 8), std::lround(p.y * 8)}] = k;
  }
  // Clutter: isolated points between the dots.
  std::uniform_real_distribution<double> ux(300, 1700), uy(300, 1200);
  for (int i = 0; i < 15; ++i) pts.emplace_back(ux(rng), uy(rng));
  std::shuffle(pts.begin(), pts.end(), rng);

  const GroupedLines lines = group_lines(pts, 0.0);
  std::printf("%s\n", describe_lines(lines).c_str());
  ASSERT_EQ(lines.horizontal.size(), 40u);  // 41 rows, one missing
  ASSERT_EQ(lines.vertical.size(), 53u);
  // Every horizontal line holds dots of one grid row; indices are consecutive except for the gap.
  for (std::size_t i = 0; i < lines.horizontal.size(); ++i) {
    const GridLine& l = lines.horizontal[i];
    std::set<int> rows;
    for (const auto& p : l.points) {
      const auto it = label.find({std::lround(p.x * 8), std::lround(p.y * 8)});
      ASSERT_NE(it, label.end()) << "clutter point (" << p.x << ", " << p.y << ") grouped";
      rows.insert(it->second.first);
    }
    ASSERT_EQ(rows.size(), 1u) << "line " << l.index << " mixes grid rows";
    EXPECT_EQ(l.index - lines.horizontal[0].index, *rows.begin() + 20)
        << "index of grid row " << *rows.begin();
  }
  for (const auto& l : lines.vertical) {
    std::set<int> cols;
    for (const auto& p : l.points) {
      const auto it = label.find({std::lround(p.x * 8), std::lround(p.y * 8)});
      ASSERT_NE(it, label.end());
      cols.insert(it->second.second);
    }
    ASSERT_EQ(cols.size(), 1u) << "vertical line " << l.index << " mixes grid columns";
    EXPECT_EQ(l.index - lines.vertical[0].index, *cols.begin() + 26);
  }
  // Row -2 kept its two halves together across the 4-dot gap.
  const GridLine& row_m2 = lines.horizontal[18];
  EXPECT_GE(row_m2.points.size(), 40u);
}

TEST(LineGrouping, ResidualDotRemovalDropsTheOffDot) {
  std::vector<GridLine> lines(1);
  for (int i = 0; i < 20; ++i)
    lines[0].points.emplace_back(30.0 * i, 100 + 1e-4 * (30.0 * i - 300) * (30.0 * i - 300));
  lines[0].points[7].y += 3.0;
  const int removed = remove_residual_dots(&lines, true, 2.5);
  EXPECT_EQ(removed, 1);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].points.size(), 19u);
  // A 3-point line that loses a point is dropped with its remaining points counted.
  std::vector<GridLine> short_lines(1);
  short_lines[0].points = {{0, 0}, {10, 0}, {20, 9}};
  EXPECT_EQ(remove_residual_dots(&short_lines, true, 0.5), 0);  // 3 points fit any parabola
}

TEST(LineGrouping, DiscorpyFisheyeGroupingPoints) {
  // discorpy's tests/test_preprocessing.py: 27 horizontal lines of 37 points, 37 vertical of 27.
  const std::string path = LDC_SOURCE_DIR "/../shared/data/discorpy/test_grouping_points.csv";
  LDC_REQUIRE_SHARED_FILE(path);
  std::ifstream in(path);
  std::string line;
  std::vector<cv::Point2d> pts;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'y') continue;
    std::istringstream s(line);
    double y = 0, x = 0;
    char comma = 0;
    s >> y >> comma >> x;
    pts.emplace_back(x, y);
  }
  ASSERT_EQ(pts.size(), 999u);
  const GroupedLines lines = group_lines(pts, 0.0);
  ASSERT_EQ(lines.horizontal.size(), 27u);
  ASSERT_EQ(lines.vertical.size(), 37u);
  for (const auto& l : lines.horizontal)
    EXPECT_EQ(l.points.size(), 37u) << "horizontal " << l.index;
  for (const auto& l : lines.vertical) EXPECT_EQ(l.points.size(), 27u) << "vertical " << l.index;
  EXPECT_EQ(describe_lines(lines),
            "27 horizontal lines (37..37 points), 37 vertical lines (27..27 points)");
}

TEST(LineGrouping, TooFewPointsGiveNoLines) {
  const GroupedLines none = group_lines({{0, 0}, {10, 0}, {0, 10}}, 0.0);
  EXPECT_TRUE(none.horizontal.empty());
  EXPECT_TRUE(none.vertical.empty());
  EXPECT_EQ(describe_lines(none), "0 horizontal lines, 0 vertical lines");
}

}  // namespace
}  // namespace ldc

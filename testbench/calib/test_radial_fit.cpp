// SPDX-License-Identifier: Apache-2.0
// Tests of calib/radial_fit: radius maps, centre of distortion, backward/forward fit, residuals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "calib/radial_center.h"
#include "calib/radial_fit.h"
#include "host/util/error.h"

namespace ldc {
namespace {

// A known barrel lens on a 1600 x 1200 frame (about 3 % at the corners).
VoRadialModel truth_model() {
  VoRadialModel m;
  m.center = {812.3, 589.7};
  m.backward = {1.0, -5.0e-6, -2.5e-8, 2.0e-12, -1.0e-15};
  return m;
}

cv::Point2d distort(const VoRadialModel& m, const cv::Point2d& u) {
  const cv::Point2d v = u - m.center;
  const double r = std::hypot(v.x, v.y);
  return r > 0 ? m.center + v * (distort_radius(m.backward, r) / r) : m.center;
}

// Grid lines of an undistorted target (pitch px, rotated by `angle`, optionally seen through the
// homography `h`), distorted by `m`, kept where the distorted dot is inside the frame, with
// Gaussian noise of `noise` px (seeded).
GroupedLines synthetic_lines(const VoRadialModel& m, double pitch, double angle,
                             const cv::Matx33d& h, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  const int half = 40;
  std::vector<std::vector<cv::Point2d>> grid(2 * half + 1, std::vector<cv::Point2d>(2 * half + 1));
  std::vector<std::vector<char>> inside(2 * half + 1, std::vector<char>(2 * half + 1, 0));
  for (int r = -half; r <= half; ++r) {
    for (int c = -half; c <= half; ++c) {
      const double x = c * pitch, y = r * pitch;
      const cv::Point2d q(std::cos(angle) * x - std::sin(angle) * y,
                          std::sin(angle) * x + std::cos(angle) * y);
      const cv::Vec3d p = h * cv::Vec3d(q.x, q.y, 1.0);
      const cv::Point2d u = m.center + cv::Point2d(p[0] / p[2], p[1] / p[2]);
      cv::Point2d d = distort(m, u);
      if (noise > 0) d += cv::Point2d(n(rng), n(rng));
      const auto ri = static_cast<std::size_t>(r + half), ci = static_cast<std::size_t>(c + half);
      grid[ri][ci] = d;
      inside[ri][ci] = d.x >= 8 && d.x <= 1591 && d.y >= 8 && d.y <= 1191;
    }
  }
  GroupedLines lines;
  lines.pitch = pitch;
  for (int k = -half; k <= half; ++k) {
    GridLine hl, vl;
    hl.index = vl.index = k + half;
    for (int j = -half; j <= half; ++j) {
      const auto ku = static_cast<std::size_t>(k + half), ju = static_cast<std::size_t>(j + half);
      if (inside[ku][ju]) hl.points.push_back(grid[ku][ju]);
      if (inside[ju][ku]) vl.points.push_back(grid[ju][ku]);
    }
    if (hl.points.size() >= 5) lines.horizontal.push_back(hl);
    if (vl.points.size() >= 5) lines.vertical.push_back(vl);
  }
  return lines;
}

// Backward-map error over the 1600 x 1200 output frame (every 4 px): RMS and max of
// |true source position - estimated source position|. The scale of the undistorted image is a
// free choice of any radial model (fit_radial fixes k0 = 1, an extrapolation to r = 0 whose
// noise is ~1e-4); it is factored out: the estimate is evaluated at c + s (p - c) with the
// least-squares s (one Gauss-Newton step from 1), reported in *scale.
void map_error(const VoRadialModel& truth, const VoRadialModel& est, double* rms, double* max,
               double* scale = nullptr) {
  double num = 0, den = 0;
  for (int y = 0; y < 1200; y += 4) {
    for (int x = 0; x < 1600; x += 4) {
      const cv::Point2d p(x, y);
      const cv::Point2d v = p - est.center;
      const cv::Point2d g =
          v * distort_radius_slope(est.backward, std::hypot(v.x, v.y));  // d map / d s
      const cv::Point2d e = distort(truth, p) - distort(est, p);
      num += e.dot(g);
      den += g.dot(g);
    }
  }
  const double s = 1.0 + (den > 0 ? num / den : 0.0);
  double s2 = 0, mx = 0;
  int n = 0;
  for (int y = 0; y < 1200; y += 4) {
    for (int x = 0; x < 1600; x += 4) {
      const cv::Point2d p(x, y);
      const double e =
          cv::norm(distort(truth, p) - distort(est, est.center + (p - est.center) * s));
      s2 += e * e;
      mx = std::max(mx, e);
      ++n;
    }
  }
  *rms = std::sqrt(s2 / n);
  *max = mx;
  if (scale) *scale = s;
}

TEST(VoRadialFit, RadiusMapsInvertEachOther) {
  const std::vector<double> k = truth_model().backward;
  for (double r : {0.0, 1.0, 250.0, 999.5, 1400.0}) {
    double u = -1;
    ASSERT_TRUE(undistort_radius(k, distort_radius(k, r), &u));
    EXPECT_NEAR(u, r, 1e-9);
  }
  // r_d(1000) = 1000 (1 - 0.005 - 0.025 + 0.002 - 0.001) = 971.
  EXPECT_NEAR(distort_radius(k, 1000.0), 971.0, 1e-9);
  EXPECT_NEAR(distort_radius_slope({1.0, 0.0, -1e-7}, 1000.0), 0.7, 1e-12);
}

TEST(VoRadialFit, MonotonicCheckFindsTheFold) {
  // r_d = r - 1e-7 r^3 folds where 1 - 3e-7 r^2 = 0: r_u = 1825.74, r_d = 1217.16.
  const RadialMonotonic bad = check_radial_monotonic({1.0, 0.0, -1e-7}, 1500.0);
  EXPECT_FALSE(bad.ok);
  EXPECT_NEAR(bad.largest_valid_radius, 1217.16, 0.01);
  const RadialMonotonic good = check_radial_monotonic({1.0, 0.0, -1e-7}, 1200.0);
  EXPECT_TRUE(good.ok);
  double u = 0;
  EXPECT_FALSE(undistort_radius({1.0, 0.0, -1e-7}, 1300.0, &u));
}

TEST(VoRadialFit, MaxCornerRadius) {
  EXPECT_DOUBLE_EQ(max_corner_radius({0, 0}, 4, 5), 5.0);  // corner (3, 4)
  EXPECT_DOUBLE_EQ(max_corner_radius({3, 4}, 4, 5), 5.0);  // corner (0, 0)
}

TEST(VoRadialFit, StraightnessResidualsOfKnownPoints) {
  GroupedLines lines;
  lines.horizontal.push_back({0, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}});
  // y = 0.5 except one point 0.4 px off.
  lines.horizontal.push_back({1, {{0, 0.5}, {1, 0.5}, {2, 0.9}, {3, 0.5}}});
  lines.vertical.push_back({0, {{5, 0}, {5, 10}}});
  const Residuals r = straightness_residuals(lines, {0, 0});
  EXPECT_EQ(r.horizontal.all.count, 8);
  ASSERT_EQ(r.horizontal.lines.size(), 2u);
  EXPECT_NEAR(r.horizontal.lines[0].stats.max, 0.0, 1e-12);
  // LSQ y = a x + b through (0,.5),(1,.5),(2,.9),(3,.5): a = 0.04, b = 0.54.
  EXPECT_NEAR(r.horizontal.lines[1].stats.max, 0.28 / std::hypot(1.0, 0.04), 1e-9);
  EXPECT_NEAR(r.vertical.all.max, 0.0, 1e-12);
  EXPECT_NEAR(r.horizontal.points[4].radius, 0.5, 1e-12);
}

TEST(VoRadialFit, CoarseCentreFromCurvatureZeroCrossing) {
  const VoRadialModel t = truth_model();
  const GroupedLines lines = synthetic_lines(t, 30.0, 0.01, cv::Matx33d::eye(), 0.0, 1);
  const cv::Point2d c = find_center_coarse(lines);
  EXPECT_NEAR(c.x, t.center.x, 0.5);
  EXPECT_NEAR(c.y, t.center.y, 0.5);
}

TEST(VoRadialFit, RecoversTheMapExactlyWithoutNoise) {
  const VoRadialModel t = truth_model();
  const GroupedLines lines = synthetic_lines(t, 30.0, 0.01, cv::Matx33d::eye(), 0.0, 1);
  for (bool perspective : {false, true}) {
    SCOPED_TRACE(perspective ? "perspective" : "parallel lines");
    VoFitOptions o;
    o.perspective = perspective;
    const VoRadialFit fit = fit_radial(lines, t.center, max_corner_radius(t.center, 1600, 1200), o);
    double rms = 0, mx = 0, scale = 0;
    map_error(t, fit.model, &rms, &mx, &scale);
    EXPECT_LT(rms, 1e-4);
    EXPECT_LT(mx, 5e-4);
    EXPECT_NEAR(scale, 1.0, 1e-7);
    EXPECT_NEAR(fit.model.backward[0], 1.0, 1e-12);  // the scale gauge
    const Residuals after = straightness_residuals(undistort_lines(lines, fit.model), t.center);
    EXPECT_LT(after.horizontal.all.max, 1e-3);
    EXPECT_LT(after.vertical.all.max, 1e-3);
    // The forward polynomial inverts the backward one over the image.
    EXPECT_LT(fit.forward_max_error, 0.05);
    ASSERT_EQ(fit.model.forward.size(), 5u);
  }
}

TEST(VoRadialFit, SingleLinearFitOfVoIsCloseToo) {
  const VoRadialModel t = truth_model();
  const GroupedLines lines = synthetic_lines(t, 30.0, 0.01, cv::Matx33d::eye(), 0.0, 1);
  VoFitOptions o;
  o.refine_iterations = 0;
  o.perspective = false;
  const VoRadialFit fit = fit_radial(lines, t.center, max_corner_radius(t.center, 1600, 1200), o);
  double rms = 0, mx = 0;
  map_error(t, fit.model, &rms, &mx);
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(mx, 0.15);
}

TEST(VoRadialFit, NoisyDotsFullChainMeetsMapBounds) {
  const unsigned seed = 20240611;
  std::printf("seed %u\n", seed);
  const VoRadialModel t = truth_model();
  const GroupedLines lines = synthetic_lines(t, 30.0, 0.01, cv::Matx33d::eye(), 0.05, seed);
  const cv::Point2d c = find_center_coarse(lines);
  const VoRadialFit fit = fit_radial(lines, c, max_corner_radius(c, 1600, 1200));
  double rms = 0, mx = 0, scale = 0;
  map_error(t, fit.model, &rms, &mx, &scale);
  std::printf("centre (%.3f, %.3f), map rms %.4f max %.4f px, scale %.6f\n", c.x, c.y, rms, mx,
              scale);
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(mx, 0.15);
  EXPECT_NEAR(scale, 1.0, 5e-4);
}

TEST(VoRadialFit, PerspectiveOptionHandlesATiltedTarget) {
  const VoRadialModel t = truth_model();
  // A slight tilt: 3e-5 / px of projective depth change across the frame.
  const cv::Matx33d h(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 3e-5, -2e-5, 1.0);
  const GroupedLines lines = synthetic_lines(t, 30.0, 0.01, h, 0.02, 7);
  const cv::Point2d c = find_center_coarse(lines);
  VoFitOptions persp, parallel;
  persp.perspective = true;
  parallel.perspective = false;
  const VoRadialFit with = fit_radial(lines, c, max_corner_radius(c, 1600, 1200), persp);
  const VoRadialFit without = fit_radial(lines, c, max_corner_radius(c, 1600, 1200), parallel);
  double rms_with = 0, max_with = 0, rms_without = 0, max_without = 0;
  map_error(t, with.model, &rms_with, &max_with);
  map_error(t, without.model, &rms_without, &max_without);
  std::printf("centre (%.3f, %.3f); map rms %.4f (perspective) vs %.4f px\n", c.x, c.y, rms_with,
              rms_without);
  EXPECT_LT(rms_with, 0.05);
  EXPECT_LT(max_with, 0.15);
  const Residuals r_with = straightness_residuals(undistort_lines(lines, with.model), c);
  const Residuals r_without = straightness_residuals(undistort_lines(lines, without.model), c);
  EXPECT_LT(r_with.horizontal.all.rms, r_without.horizontal.all.rms);
}

TEST(VoRadialFit, FineCentreStaysAtTheMinimum) {
  const VoRadialModel t = truth_model();
  const GroupedLines lines = synthetic_lines(t, 30.0, 0.01, cv::Matx33d::eye(), 0.0, 1);
  FineCenterOptions fo;
  fo.radius = 10;
  fo.step = 4;
  fo.min_step = 0.5;
  const cv::Point2d c = find_center_fine(lines, t.center + cv::Point2d(3, -2), 1015.0, {}, fo);
  EXPECT_NEAR(c.x, t.center.x, 1.0);
  EXPECT_NEAR(c.y, t.center.y, 1.0);
}

TEST(VoRadialFit, RejectsTooFewLinesAndStraightLines) {
  GroupedLines two;
  two.horizontal = {{0, {{0, 0}, {1, 0}, {2, 0}}}, {1, {{0, 1}, {1, 1}, {2, 1}}}};
  two.vertical = two.horizontal;
  EXPECT_THROW(find_center_coarse(two), Error);
  EXPECT_THROW(fit_radial(two, {1, 1}, 10.0), Error);
  // No distortion: every line is straight, the curvature has no trend.
  VoRadialModel flat = truth_model();
  flat.backward = {1.0};
  const GroupedLines straight = synthetic_lines(flat, 30.0, 0.01, cv::Matx33d::eye(), 0.0, 1);
  try {
    find_center_coarse(straight);
    ADD_FAILURE() << "no error for straight lines";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kModel);
    EXPECT_NE(std::string(e.what()).find("no measurable radial distortion"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ldc

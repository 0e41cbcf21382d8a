// SPDX-License-Identifier: Apache-2.0
// Tests of calib/dots_calibrator (and residual_plot): rendered targets with known lenses, the
// real discorpy dot_pattern_01 image, degenerate inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "calib/dots_calibrator.h"
#include "calib/residual_plot.h"
#include "host/util/error.h"
#include "host/util/file_util.h"
#include "testbench/shared_data.h"

namespace ldc {
namespace {

constexpr int kW = 1600, kH = 1200;

// The known lens: barrel, about 3 % at the corners, centre off the image centre.
VoRadialModel truth_model() {
  VoRadialModel m;
  m.center = {812.3, 589.7};
  m.backward = {1.0, -5.0e-6, -2.5e-8, 2.0e-12, -1.0e-15};
  return m;
}

double poly_ratio(const std::vector<double>& k, double r) {
  double f = 0;
  for (auto it = k.rbegin(); it != k.rend(); ++it) f = f * r + *it;
  return f;
}

cv::Point2d distort(const VoRadialModel& m, const cv::Point2d& u) {
  return m.center + (u - m.center) * poly_ratio(m.backward, cv::norm(u - m.center));
}

// Test-local inverse of distort (Newton on the radius), independent of the code under test.
cv::Point2d undistort(const VoRadialModel& m, const cv::Point2d& d) {
  const cv::Point2d v = d - m.center;
  const double rd = cv::norm(v);
  if (rd == 0) return m.center;
  double r = rd;
  for (int i = 0; i < 30; ++i) {
    const double h = 1e-3;
    const double g = r * poly_ratio(m.backward, r) - rd;
    const double dg =
        ((r + h) * poly_ratio(m.backward, r + h) - (r - h) * poly_ratio(m.backward, r - h)) /
        (2 * h);
    r -= g / dg;
  }
  return m.center + v * (r / rd);
}

// A dot target: dots of `radius` target px on a grid of `pitch`, rotated by `angle`, seen through
// the homography `h` (target px -> undistorted px relative to the centre of distortion), then
// through the lens. Rendered with 4 x 4 supersampling (each pixel centre mapped exactly, the
// sub-samples by the local Jacobian), a vignette (30 % at the corners), noise of 2 grey levels.
struct Scene {
  VoRadialModel lens = truth_model();
  cv::Matx33d h = cv::Matx33d::eye();
  double pitch = 30, radius = 7, angle = 0.01;
};

cv::Point2d target_to_undistorted(const Scene& s, const cv::Point2d& q) {
  const cv::Point2d r(std::cos(s.angle) * q.x - std::sin(s.angle) * q.y,
                      std::sin(s.angle) * q.x + std::cos(s.angle) * q.y);
  const cv::Vec3d p = s.h * cv::Vec3d(r.x, r.y, 1.0);
  return s.lens.center + cv::Point2d(p[0] / p[2], p[1] / p[2]);
}

cv::Point2d undistorted_to_target(const Scene& s, const cv::Point2d& u) {
  const cv::Vec3d p = s.h.inv() * cv::Vec3d(u.x - s.lens.center.x, u.y - s.lens.center.y, 1.0);
  const cv::Point2d r(p[0] / p[2], p[1] / p[2]);
  return {std::cos(s.angle) * r.x + std::sin(s.angle) * r.y,
          -std::sin(s.angle) * r.x + std::cos(s.angle) * r.y};
}

cv::Mat render(const Scene& s, unsigned seed) {
  cv::Mat cover(kH, kW, CV_32F, cv::Scalar(0));
  constexpr int kSs = 4;
  for (int i = -30; i <= 30; ++i) {
    for (int j = -40; j <= 40; ++j) {
      const cv::Point2d q(j * s.pitch, i * s.pitch);
      const cv::Point2d d = distort(s.lens, target_to_undistorted(s, q));
      if (d.x < -20 || d.y < -20 || d.x > kW + 20 || d.y > kH + 20) continue;
      // Jacobian of target coordinates per distorted px, at the dot centre.
      const double e = 0.5;
      const cv::Point2d qx = undistorted_to_target(s, undistort(s.lens, d + cv::Point2d(e, 0)));
      const cv::Point2d qx0 = undistorted_to_target(s, undistort(s.lens, d - cv::Point2d(e, 0)));
      const cv::Point2d qy = undistorted_to_target(s, undistort(s.lens, d + cv::Point2d(0, e)));
      const cv::Point2d qy0 = undistorted_to_target(s, undistort(s.lens, d - cv::Point2d(0, e)));
      const cv::Point2d jx = (qx - qx0) / (2 * e), jy = (qy - qy0) / (2 * e);
      const double reach = s.radius / std::min(cv::norm(jx), cv::norm(jy)) + 2.0;
      const int x0 = std::max(0, static_cast<int>(d.x - reach)),
                x1 = std::min(kW - 1, static_cast<int>(d.x + reach) + 1);
      const int y0 = std::max(0, static_cast<int>(d.y - reach)),
                y1 = std::min(kH - 1, static_cast<int>(d.y + reach) + 1);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const cv::Point2d qp = undistorted_to_target(s, undistort(s.lens, cv::Point2d(x, y))) - q;
          int inside = 0;
          for (int sy = 0; sy < kSs; ++sy) {
            for (int sx = 0; sx < kSs; ++sx) {
              const double ox = (sx + 0.5) / kSs - 0.5, oy = (sy + 0.5) / kSs - 0.5;
              const cv::Point2d qs = qp + jx * ox + jy * oy;
              inside += qs.dot(qs) <= s.radius * s.radius ? 1 : 0;
            }
          }
          cover.at<float>(y, x) += static_cast<float>(inside) / (kSs * kSs);
        }
      }
    }
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 2.0);
  cv::Mat img(kH, kW, CV_8UC1);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const double r2 =
          (std::pow(x - 0.5 * kW, 2) + std::pow(y - 0.5 * kH, 2)) / (0.25 * (kW * kW + kH * kH));
      const double v = (230.0 - 200.0 * cover.at<float>(y, x)) * (1.0 - 0.3 * r2) + noise(rng);
      img.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(v);
    }
  }
  return img;
}

// Backward-map error over the output frame (every 4 px), with the free scale of the corrected
// image factored out (one Gauss-Newton step; see test_radial_fit.cpp).
void map_error(const VoRadialModel& truth, const LensModel& lens, double* rms, double* max,
               double* scale) {
  VoRadialModel est;
  est.center = {lens.xcenter, lens.ycenter};
  est.backward = lens.radial;
  double num = 0, den = 0;
  for (int y = 0; y < kH; y += 4) {
    for (int x = 0; x < kW; x += 4) {
      const cv::Point2d p(x, y), v = p - est.center;
      const double r = cv::norm(v), h = 1e-3;
      const double slope =
          ((r + h) * poly_ratio(est.backward, r + h) - r * poly_ratio(est.backward, r)) / h;
      const cv::Point2d g = v * slope, e = distort(truth, p) - distort(est, p);
      num += e.dot(g);
      den += g.dot(g);
    }
  }
  *scale = 1.0 + num / den;
  double s2 = 0, mx = 0;
  int n = 0;
  for (int y = 0; y < kH; y += 4) {
    for (int x = 0; x < kW; x += 4) {
      const cv::Point2d p(x, y);
      const double e =
          cv::norm(distort(truth, p) - distort(est, est.center + (p - est.center) * *scale));
      s2 += e * e;
      mx = std::max(mx, e);
      ++n;
    }
  }
  *rms = std::sqrt(s2 / n);
  *max = mx;
}

std::string out_dir() {
  const std::string d = std::string(LDC_BINARY_DIR) + "/test_out/dots_calibrator";
  make_directories(d);
  return d;
}

// The plain scene is rendered once and shared (rendering dominates the tests' time).
const cv::Mat& plain_scene() {
  static const cv::Mat img = render(Scene{}, 101);
  return img;
}

void expect_map_bounds(const Scene& scene, const DotsCalibrationOptions& opt, unsigned seed) {
  std::printf("noise seed %u\n", seed);
  const cv::Mat img = seed == 101 ? plain_scene() : render(scene, seed);
  const DotsCalibration c = calibrate_dots(img, opt, "synthetic");
  double rms = 0, mx = 0, scale = 0;
  map_error(scene.lens, c.lens, &rms, &mx, &scale);
  std::printf(
      "%zu dots, %zu + %zu lines, centre (%.3f, %.3f) vs (%.3f, %.3f); map rms %.4f max %.4f px "
      "(scale %.6f);"
      " residual after mean %.4f / %.4f px\n",
      c.detection.dots.size(), c.lines.horizontal.size(), c.lines.vertical.size(), c.lens.xcenter,
      c.lens.ycenter, scene.lens.center.x, scene.lens.center.y, rms, mx, scale,
      c.after.horizontal.all.mean, c.after.vertical.all.mean);
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(mx, 0.15);
  EXPECT_NEAR(scale, 1.0, 5e-4);
  EXPECT_NEAR(c.lens.xcenter, scene.lens.center.x, 2.0);
  EXPECT_NEAR(c.lens.ycenter, scene.lens.center.y, 2.0);
  EXPECT_LT(c.after.horizontal.all.mean, 0.03);
  EXPECT_LT(c.after.vertical.all.mean, 0.03);
}

TEST(DotsCalibrator, RecoversTheMapOfARenderedTarget) {
  expect_map_bounds(Scene{}, {}, 101);
}

TEST(DotsCalibrator, ParallelLineModelOfVoRecoversItToo) {
  DotsCalibrationOptions opt;
  opt.fit.perspective = false;
  expect_map_bounds(Scene{}, opt, 101);
}

// Ground truth over a family: barrel and pincushion lenses of different strength and order,
// centres of distortion spread over the frame (none at the image centre), one noise seed each
// (printed). The default (fine centre) meets the map bounds on every one; the coarse centre alone
// is measured beside it, and the fine search must not be worse than it on any lens.
TEST(DotsCalibrator, FamilyOfLensesAndCentres) {
  struct Lens {
    const char* name;
    cv::Point2d center;
    std::vector<double> backward;
  };
  const Lens family[] = {
      {"mild barrel, left of centre", {741.6, 612.4}, {1.0, -2.0e-6, -1.5e-8, 0.0, 0.0}},
      {"strong barrel, up right", {861.9, 548.2}, {1.0, -8.0e-6, -3.0e-8, 4.0e-12, 0.0}},
      {"pincushion, low", {783.0, 640.5}, {1.0, 4.0e-6, 1.0e-8, 0.0, 0.0}},
      {"barrel with a sign change, far right",
       {905.3, 575.8},
       {1.0, -6.0e-6, 2.0e-9, -1.0e-11, 0.0}},
  };
  unsigned seed = 301;
  for (const Lens& l : family) {
    Scene s;
    s.lens.center = l.center;
    s.lens.backward = l.backward;
    std::printf("%s: centre (%.1f, %.1f), noise seed %u\n", l.name, l.center.x, l.center.y, seed);
    const cv::Mat img = render(s, seed++);
    DotsCalibrationOptions coarse_opt;
    coarse_opt.fine_center = false;
    const DotsCalibration fine = calibrate_dots(img, {}, "synthetic");
    const DotsCalibration coarse = calibrate_dots(img, coarse_opt, "synthetic");
    double rms = 0, mx = 0, scale = 0, crms = 0, cmx = 0, cscale = 0;
    map_error(s.lens, fine.lens, &rms, &mx, &scale);
    map_error(s.lens, coarse.lens, &crms, &cmx, &cscale);
    std::printf(
        "  fine (default): centre off by (%.3f, %.3f) px, map rms %.4f max %.4f px, centre %.0f ms"
        "\n  coarse: centre off by (%.3f, %.3f) px, map rms %.4f max %.4f px, centre %.0f ms\n",
        fine.lens.xcenter - l.center.x, fine.lens.ycenter - l.center.y, rms, mx, fine.timing.center,
        coarse.lens.xcenter - l.center.x, coarse.lens.ycenter - l.center.y, crms, cmx,
        coarse.timing.center);
    EXPECT_LT(rms, 0.05) << l.name;
    EXPECT_LT(mx, 0.15) << l.name;
    EXPECT_NEAR(fine.lens.xcenter, l.center.x, 2.0) << l.name;
    EXPECT_NEAR(fine.lens.ycenter, l.center.y, 2.0) << l.name;
    EXPECT_LE(rms, crms * 1.05 + 0.005) << l.name << ": the fine centre is worse than the coarse";
  }
}

TEST(DotsCalibrator, GivenCentreIsKept) {
  DotsCalibrationOptions opt;
  opt.center = cv::Point2d(812.3, 589.7);
  const DotsCalibration c = calibrate_dots(plain_scene(), opt, "synthetic");
  EXPECT_EQ(c.lens.xcenter, 812.3);
  EXPECT_EQ(c.lens.ycenter, 589.7);
  EXPECT_EQ(dots_report(c, opt)["center"]["method"], "given");
}

TEST(DotsCalibrator, RecoversTheMapOfATiltedTarget) {
  Scene s;
  s.h = cv::Matx33d(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 2e-5, -1.5e-5, 1.0);
  expect_map_bounds(s, {}, 202);
}

TEST(DotsCalibrator, ResultCarriesProvenanceReportAndPlot) {
  const DotsCalibrationOptions opt;
  const DotsCalibration c = calibrate_dots(plain_scene(), opt, "synthetic.png");
  EXPECT_EQ(c.lens.kind, LensKind::kRadial);
  EXPECT_EQ(c.lens.direction, MapDirection::kUndistortedToDistorted);
  EXPECT_EQ(c.lens.image_width, kW);
  EXPECT_EQ(c.lens.image_height, kH);
  ASSERT_EQ(c.lens.radial.size(), 5u);
  EXPECT_DOUBLE_EQ(c.lens.radial[0], 1.0);
  EXPECT_EQ(c.lens.provenance["source"], "synthetic.png");
  EXPECT_EQ(c.lens.provenance["settings"]["fit"]["num_coef"], 5);
  EXPECT_LT(c.lens.provenance["residuals_px"]["after"]["horizontal"]["max"].get<double>(), 0.2);
  EXPECT_GT(c.lens.provenance["residuals_px"]["before"]["horizontal"]["max"].get<double>(), 5.0);
  const nlohmann::json report = dots_report(c, opt);
  EXPECT_EQ(report["format"], "ldc-dots-report");
  EXPECT_EQ(report["version"], kDotsReportVersion);
  EXPECT_EQ(report["residuals_px"]["after"]["vertical"]["radius_residual"].size(),
            static_cast<std::size_t>(c.after.vertical.all.count));
  EXPECT_EQ(report["residuals_px"]["after"]["horizontal"]["lines"].size(),
            c.lines.horizontal.size());
  const std::string png = out_dir() + "/synthetic_residuals.png";
  write_residual_plot(c.after, "synthetic", png);
  const cv::Mat plot = cv::imread(png);
  EXPECT_EQ(plot.cols, 1200);
  EXPECT_EQ(plot.rows, 40 + 2 * 420);
}

void expect_input_error(const cv::Mat& img, const DotsCalibrationOptions& opt,
                        const std::string& needle) {
  try {
    calibrate_dots(img, opt, "case.png");
    ADD_FAILURE() << "no error; expected '" << needle << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kInput) << e.what();
    const std::string what = e.what();
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_NE(what.find("case.png"), std::string::npos) << what;
    EXPECT_NE(what.find("contrast threshold"), std::string::npos) << what;  // where/how it looked
  }
}

TEST(DotsCalibrator, BlankImageIsAClearError) {
  expect_input_error(cv::Mat(600, 800, CV_8UC1, cv::Scalar(200)), {},
                     "found 0 dots, need at least 20");
}

TEST(DotsCalibrator, ThreeDotsIsAClearError) {
  cv::Mat img(600, 800, CV_8UC1, cv::Scalar(220));
  for (int i = 0; i < 3; ++i)
    cv::circle(img, {300 + 40 * i, 300}, 8, cv::Scalar(20), cv::FILLED, cv::LINE_AA);
  expect_input_error(img, {}, "found 3 dots");
}

TEST(DotsCalibrator, TooFewLinesIsAClearError) {
  cv::Mat img(600, 800, CV_8UC1, cv::Scalar(220));
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 8; ++c)
      cv::circle(img, {250 + 40 * c, 240 + 40 * r}, 8, cv::Scalar(20), cv::FILLED, cv::LINE_AA);
  }
  expect_input_error(
      img, {}, "grouped 4 horizontal and 8 vertical lines from 32 dots, need at least 5 of each");
}

TEST(DotsCalibrator, UnreadableFileIsAnInputError) {
  try {
    calibrate_dots_file(out_dir() + "/no_such_image.png");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kInput);
    EXPECT_NE(std::string(e.what()).find("no_such_image.png"), std::string::npos);
  }
}

TEST(DotsCalibrator, RealDotPattern01MeetsDiscorpyResiduals) {
  const std::string path = LDC_SOURCE_DIR "/../shared/data/discorpy/dot_pattern_01.jpg";
  LDC_REQUIRE_SHARED_FILE(path);
  const DotsCalibration c = calibrate_dots_file(path);
  std::printf(
      "%zu dots, %zu + %zu lines, %d outliers; centre (%.3f, %.3f); after: hor max %.3f mean %.4f, "
      "ver max %.3f mean %.4f px; %.0f ms\n",
      c.detection.dots.size(), c.lines.horizontal.size(), c.lines.vertical.size(),
      c.outliers_removed, c.lens.xcenter, c.lens.ycenter, c.after.horizontal.all.max,
      c.after.horizontal.all.mean, c.after.vertical.all.max, c.after.vertical.all.mean,
      c.timing.total);
  // discorpy 1.7.0, demo_01: max 0.460 / 0.360, mean 0.096 / 0.068 px.
  EXPECT_LE(c.after.horizontal.all.max, 0.46);
  EXPECT_LE(c.after.vertical.all.max, 0.36);
  EXPECT_LE(c.after.horizontal.all.mean, 0.096);
  EXPECT_LE(c.after.vertical.all.mean, 0.068);
  EXPECT_GE(c.lines.horizontal.size(), 60u);
  EXPECT_GE(c.lines.vertical.size(), 90u);
  // External reference: discorpy's published centre (1252.15, 1008.91), from its own
  // definition (midpoint of the two lines around the curvature sign change): ours is within half
  // a pitch (13 px) of it, and the lines corrected around ours are straighter than around it
  // (the same fit with discorpy's centre given).
  EXPECT_LT(std::abs(c.lens.xcenter - 1252.15), 13.0);
  EXPECT_LT(std::abs(c.lens.ycenter - 1008.91), 13.0);
  DotsCalibrationOptions at_discorpy;
  at_discorpy.center = cv::Point2d(1252.15, 1008.91);
  const DotsCalibration d = calibrate_dots_file(path, at_discorpy);
  std::printf("rms residual after: ours %.4f / %.4f px, at discorpy's centre %.4f / %.4f px\n",
              c.after.horizontal.all.rms, c.after.vertical.all.rms, d.after.horizontal.all.rms,
              d.after.vertical.all.rms);
  EXPECT_LT(c.after.horizontal.all.rms, d.after.horizontal.all.rms);
  EXPECT_LT(c.after.vertical.all.rms, d.after.vertical.all.rms);
  // Regression only (what this code measured, 2026-12-17, with the fine centre by default):
  // (1257.345, 1019.287); the coarse centre alone gave (1256.85, 1019.79).
  EXPECT_NEAR(c.lens.xcenter, 1257.35, 1.0);
  EXPECT_NEAR(c.lens.ycenter, 1019.29, 1.0);
  EXPECT_TRUE(c.monotonic.ok);
}

// The acceptance figures in one configuration: discorpy's centre definition reproduces
// its published centre to 1 px, and the residuals stay within discorpy's published ones.
TEST(DotsCalibrator, RealDotPattern01DiscorpyCentreWithinOnePixel) {
  const std::string path = LDC_SOURCE_DIR "/../shared/data/discorpy/dot_pattern_01.jpg";
  LDC_REQUIRE_SHARED_FILE(path);
  DotsCalibrationOptions opt;
  opt.discorpy_center = true;
  opt.fine_center = false;  // discorpy's coarse centre as it is (`--discorpy-center` in the CLI)
  const DotsCalibration c = calibrate_dots_file(path, opt);
  std::printf(
      "discorpy centre: (%.3f, %.3f); after: hor max %.3f mean %.4f, ver max %.3f mean %.4f px\n",
      c.lens.xcenter, c.lens.ycenter, c.after.horizontal.all.max, c.after.horizontal.all.mean,
      c.after.vertical.all.max, c.after.vertical.all.mean);
  EXPECT_NEAR(c.lens.xcenter, 1252.15, 1.0);
  EXPECT_NEAR(c.lens.ycenter, 1008.91, 1.0);
  EXPECT_LE(c.after.horizontal.all.max, 0.46);
  EXPECT_LE(c.after.vertical.all.max, 0.36);
  EXPECT_LE(c.after.horizontal.all.mean, 0.096);
  EXPECT_LE(c.after.vertical.all.mean, 0.068);
  EXPECT_EQ(dots_report(c, opt)["center"]["method"], "coarse-midpoint (discorpy)");
}

}  // namespace
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Tests of the synthetic target renderer and its ground truth (calib/target_renderer.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "calib/target_renderer.h"
#include "host/lens/lens_model.h"
#include "host/util/error.h"

namespace ldc {
namespace {

constexpr int kWidth = 640, kHeight = 480;

LensModel identity_lens() {
  LensModel lens;
  lens.kind = LensKind::kBrown;
  lens.image_width = kWidth;
  lens.image_height = kHeight;
  lens.camera = {500, 500, 319.5, 239.5};
  return lens;
}

LensModel strong_barrel() {
  LensModel lens = identity_lens();
  lens.camera = {420, 420, 322.0, 236.5};
  lens.brown = {-0.36, 0.14, 0.0005, -0.0004, -0.02, 0, 0, 0};
  return lens;
}

/// Intensity-weighted centroid of (image - background) in a window around (x, y).
cv::Point2d centroid(const cv::Mat& img, double x, double y, int half, double background) {
  double sw = 0, sx = 0, sy = 0;
  const int x0 = static_cast<int>(std::lround(x)), y0 = static_cast<int>(std::lround(y));
  for (int v = y0 - half; v <= y0 + half; ++v) {
    for (int u = x0 - half; u <= x0 + half; ++u) {
      const double w = img.at<unsigned char>(v, u) - background;
      sw += w;
      sx += w * u;
      sy += w * v;
    }
  }
  return {sx / sw, sy / sw};
}

TEST(TargetRenderer, FeaturesFollowTheDocumentedGeometry) {
  TargetSpec spec;
  spec.kind = TargetSpec::kDots;
  spec.cols = 3;
  spec.rows = 2;
  spec.pitch_px = 10;
  spec.origin_x = 100;
  spec.origin_y = 50;
  spec.angle_rad = std::acos(0.0);  // 90 degrees: +X goes to +y
  const std::vector<cv::Point2d> f = target_features_undistorted(spec);
  ASSERT_EQ(f.size(), 6u);
  // Feature (c=0, r=0) is at (X, Y) = (-10, -5) -> R(90) -> (5, -10) -> + origin.
  EXPECT_NEAR(f[0].x, 105.0, 1e-12);
  EXPECT_NEAR(f[0].y, 40.0, 1e-12);
  // Feature (c=2, r=1): (X, Y) = (10, 5) -> (-5, 10).
  EXPECT_NEAR(f[5].x, 95.0, 1e-12);
  EXPECT_NEAR(f[5].y, 60.0, 1e-12);
  // With a homography that doubles x and shifts y by 3.
  spec.homography = cv::Matx33d(2, 0, 0, 0, 1, 3, 0, 0, 1);
  const std::vector<cv::Point2d> g = target_features_undistorted(spec);
  EXPECT_NEAR(g[0].x, 210.0, 1e-12);
  EXPECT_NEAR(g[0].y, 43.0, 1e-12);
}

TEST(TargetRenderer, PoseHomographyMatchesProjectPoints) {
  const CameraMatrix cam{520, 515, 322, 238.5};
  const cv::Vec3d rvec(0.3, -0.2, 0.1), tvec(0.02, -0.01, 0.5);
  const double metres_per_px = 0.001;
  const cv::Matx33d h = make_pose_homography(cam, rvec, tvec, metres_per_px);
  const cv::Matx33d k(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
  const std::vector<cv::Point3d> obj = {{0, 0, 0}, {0.12, -0.075, 0}, {-0.09, 0.06, 0}};
  std::vector<cv::Point2d> expected;
  cv::projectPoints(obj, rvec, tvec, k, cv::noArray(), expected);
  for (std::size_t i = 0; i < obj.size(); ++i) {
    const cv::Vec3d p = h * cv::Vec3d(obj[i].x / metres_per_px, obj[i].y / metres_per_px, 1);
    EXPECT_NEAR(p[0] / p[2], expected[i].x, 1e-9);
    EXPECT_NEAR(p[1] / p[2], expected[i].y, 1e-9);
  }
}

TEST(TargetRenderer, DistortedTruthMatchesOpenCvProjection) {
  // Board under a pose through a Brown lens: the truth must equal cv::projectPoints.
  const LensModel lens = strong_barrel();
  TargetSpec spec;
  spec.cols = 9;
  spec.rows = 6;
  spec.pitch_px = 30;
  const double square = 0.03;
  const cv::Vec3d rvec(-0.25, 0.3, 0.05), tvec(0.03, 0.02, 0.55);
  spec.homography = make_pose_homography(lens.camera, rvec, tvec, square / spec.pitch_px);
  const std::vector<cv::Point2d> truth = target_features_distorted(spec, lens);
  std::vector<cv::Point3d> obj;
  for (int r = 0; r < spec.rows; ++r)
    for (int c = 0; c < spec.cols; ++c) obj.emplace_back((c - 4.0) * square, (r - 2.5) * square, 0);
  const cv::Matx33d k(lens.camera.fx, 0, lens.camera.cx, 0, lens.camera.fy, lens.camera.cy, 0, 0,
                      1);
  std::vector<double> dist(lens.brown.begin(), lens.brown.begin() + 5);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(obj, rvec, tvec, k, dist, expected);
  ASSERT_EQ(truth.size(), expected.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(truth[i].x, expected[i].x, 1e-6) << "feature " << i;
    EXPECT_NEAR(truth[i].y, expected[i].y, 1e-6) << "feature " << i;
  }
}

TEST(TargetRenderer, RadialLensUsesCentreRelativePixels) {
  LensModel lens;
  lens.kind = LensKind::kRadial;
  lens.xcenter = 300;
  lens.ycenter = 200;
  lens.radial = {1.0, 0.0, -1e-6};  // r_d = r_u (1 - 1e-6 r_u^2)
  TargetSpec spec;
  spec.kind = TargetSpec::kDots;
  spec.cols = 1;
  spec.rows = 1;
  spec.origin_x = 400;  // r_u = 100 px to the right of the centre
  spec.origin_y = 200;
  const std::vector<cv::Point2d> f = target_features_distorted(spec, lens);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].x, 300 + 100 * (1 - 1e-6 * 1e4), 1e-9);  // 399.0
  EXPECT_NEAR(f[0].y, 200.0, 1e-9);
}

TEST(TargetRenderer, DotCentroidThroughIdentityLens) {
  const LensModel lens = identity_lens();
  // Sub-pixel positions covering all four quadrants of a pixel and an exact centre.
  const std::vector<cv::Point2d> centres = {
      {200.0, 150.0}, {200.3, 150.7}, {321.77, 240.12}, {410.5, 301.25}, {99.91, 399.45}};
  TargetSpec spec;
  spec.kind = TargetSpec::kDots;
  spec.cols = 1;
  spec.rows = 1;
  spec.feature_px = 6.3;
  spec.bright_features = true;
  RenderOptions opt;
  for (const cv::Point2d& c : centres) {
    spec.origin_x = c.x;
    spec.origin_y = c.y;
    const cv::Mat img = render_target(spec, lens, kWidth, kHeight, opt);
    const cv::Point2d m = centroid(img, c.x, c.y, 12, opt.dark_level);
    std::printf("dot at (%.2f, %.2f): centroid error (%+.5f, %+.5f) px\n", c.x, c.y, m.x - c.x,
                m.y - c.y);
    EXPECT_NEAR(m.x, c.x, 0.01);
    EXPECT_NEAR(m.y, c.y, 0.01);
  }
}

TEST(TargetRenderer, RenderedLevelsOfDotsAndLines) {
  const LensModel lens = identity_lens();
  TargetSpec spec;
  spec.kind = TargetSpec::kLines;
  spec.cols = 3;
  spec.rows = 3;
  spec.pitch_px = 40;
  spec.feature_px = 4;
  spec.origin_x = 320;
  spec.origin_y = 240;
  RenderOptions opt;
  const cv::Mat lines = render_target(spec, lens, kWidth, kHeight, opt);
  EXPECT_EQ(lines.type(), CV_8UC1);
  EXPECT_EQ(lines.at<unsigned char>(240, 320), 20);   // centre crossing: dark line
  EXPECT_EQ(lines.at<unsigned char>(240, 340), 20);   // on the horizontal line between crossings
  EXPECT_EQ(lines.at<unsigned char>(260, 340), 235);  // inside a cell: background
  EXPECT_EQ(lines.at<unsigned char>(240, 379), 20);   // 19 px past the last crossing (< pitch/2)
  EXPECT_EQ(lines.at<unsigned char>(240, 390), 235);  // beyond the line ends (30 px)
  EXPECT_NEAR(lines.at<unsigned char>(242, 330), 128, 1);  // half-covered: line edge at y=242
  spec.kind = TargetSpec::kDots;
  spec.bright_features = true;
  const cv::Mat dots = render_target(spec, lens, kWidth, kHeight, opt);
  EXPECT_EQ(dots.at<unsigned char>(200, 280), 235);  // dot (0, 0) centre
  EXPECT_EQ(dots.at<unsigned char>(220, 300), 20);   // between dots
}

/// RMS and max distance of each detected corner to its nearest true corner.
void corner_error(const std::vector<cv::Point2f>& corners, const std::vector<cv::Point2d>& truth,
                  double* rms, double* worst) {
  double sq = 0;
  *worst = 0;
  for (const cv::Point2f& c : corners) {
    double best = 1e9;
    for (const cv::Point2d& t : truth) best = std::min(best, std::hypot(c.x - t.x, c.y - t.y));
    sq += best * best;
    *worst = std::max(*worst, best);
  }
  *rms = std::sqrt(sq / static_cast<double>(corners.size()));
}

TEST(TargetRenderer, ChessboardCornersThroughStrongBarrel) {
  const LensModel lens = strong_barrel();
  TargetSpec spec;
  spec.kind = TargetSpec::kChessboard;
  spec.cols = 9;
  spec.rows = 6;
  spec.pitch_px = 50;
  spec.origin_x = 322;
  spec.origin_y = 236;
  spec.angle_rad = 0.2;
  RenderOptions opt;
  const cv::Mat img = render_target(spec, lens, kWidth, kHeight, opt);
  const std::vector<cv::Point2d> truth = target_features_distorted(spec, lens);
  // Displacement of the outermost corner by the lens, to show the distortion is strong.
  const std::vector<cv::Point2d> ideal = target_features_undistorted(spec);
  const double shift = std::hypot(ideal[0].x - truth[0].x, ideal[0].y - truth[0].y);
  EXPECT_GT(shift, 20.0);

  std::vector<cv::Point2f> corners;
  ASSERT_TRUE(cv::findChessboardCornersSB(img, cv::Size(9, 6), corners,
                                          cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_ACCURACY));
  ASSERT_EQ(corners.size(), truth.size());
  double rms = 0, worst = 0;
  corner_error(corners, truth, &rms, &worst);
  std::printf(
      "barrel (corner shifted %.1f px): findChessboardCornersSB vs truth rms %.4f px, "
      "max %.4f px\n",
      shift, rms, worst);
  EXPECT_LE(rms, 0.1);

  // A tighter check of the ground truth: a blurred render refined by cornerSubPix.
  opt.blur_sigma = 1.2;
  const cv::Mat blurred = render_target(spec, lens, kWidth, kHeight, opt);
  ASSERT_TRUE(cv::findChessboardCorners(blurred, cv::Size(9, 6), corners));
  cv::cornerSubPix(blurred, corners, cv::Size(7, 7), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
  corner_error(corners, truth, &rms, &worst);
  std::printf(
      "blur 1.2 px: findChessboardCorners + cornerSubPix vs truth rms %.4f px, max %.4f "
      "px\n",
      rms, worst);
  EXPECT_LE(rms, 0.03);
}

TEST(TargetRenderer, NoiseIsSeededAndReproducible) {
  const LensModel lens = identity_lens();
  TargetSpec spec;
  spec.origin_x = 320;
  spec.origin_y = 240;
  RenderOptions opt;
  opt.supersample = 1;
  opt.noise_sigma = 3;
  opt.blur_sigma = 0.7;
  opt.seed = 12345;
  std::uint64_t used = 0;
  const cv::Mat a = render_target(spec, lens, 160, 120, opt, &used);
  EXPECT_EQ(used, 12345u);
  const cv::Mat b = render_target(spec, lens, 160, 120, opt);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  opt.seed = 54321;
  const cv::Mat c = render_target(spec, lens, 160, 120, opt);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
  opt.seed = 0;  // random seed, reported
  const cv::Mat d = render_target(spec, lens, 160, 120, opt, &used);
  std::printf("random seed drawn: %llu\n", static_cast<unsigned long long>(used));
  EXPECT_NE(used, 0u);
  opt.seed = used;
  EXPECT_EQ(cv::norm(d, render_target(spec, lens, 160, 120, opt), cv::NORM_INF), 0.0);
}

TEST(TargetRenderer, BehindTheCameraIsBackground) {
  // A board seen almost edge-on: the horizon crosses the image; above it, no target.
  const LensModel lens = identity_lens();
  TargetSpec spec;
  spec.cols = 40;
  spec.rows = 40;
  spec.pitch_px = 20;
  spec.homography =
      make_pose_homography(lens.camera, cv::Vec3d(1.45, 0, 0), cv::Vec3d(0, 0.05, 0.3), 0.001);
  RenderOptions opt;
  opt.supersample = 1;
  const cv::Mat img = render_target(spec, lens, kWidth, kHeight, opt);
  EXPECT_EQ(img.at<unsigned char>(0, 320), 235);
  const std::vector<cv::Point2d> f = target_features_distorted(spec, lens);
  int behind = 0;
  for (const cv::Point2d& p : f) behind += std::isnan(p.x) ? 1 : 0;
  EXPECT_GT(behind, 0);
}

TEST(TargetRenderer, RejectsBadInput) {
  const LensModel lens = identity_lens();
  TargetSpec spec;
  RenderOptions opt;
  spec.pitch_px = 0;
  EXPECT_THROW(render_target(spec, lens, 64, 48, opt), Error);
  spec.pitch_px = 10;
  opt.supersample = 0;
  EXPECT_THROW(render_target(spec, lens, 64, 48, opt), Error);
  opt.supersample = 4;
  EXPECT_THROW(render_target(spec, lens, 0, 48, opt), Error);
  spec.homography = cv::Matx33d::zeros();
  EXPECT_THROW(render_target(spec, lens, 64, 48, opt), Error);
  spec.homography.reset();
  spec.kind = TargetSpec::kDots;
  spec.feature_px = 0;
  try {
    render_target(spec, lens, 64, 48, opt);
    FAIL() << "expected ldc::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kUsage);
    EXPECT_NE(std::string(e.what()).find("feature size"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Tests of calib/dots_detect: background normalization, thresholds, dot selection, centroids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "calib/dots_detect.h"
#include "calib/target_renderer.h"

namespace ldc {
namespace {

constexpr int kW = 480, kH = 360;

LensModel identity_lens() {
  LensModel lens;
  lens.kind = LensKind::kRadial;
  lens.direction = MapDirection::kUndistortedToDistorted;
  lens.image_width = kW;
  lens.image_height = kH;
  lens.xcenter = 0.5 * kW;
  lens.ycenter = 0.5 * kH;
  lens.radial = {1.0};
  return lens;
}

TargetSpec dot_grid(bool bright = false) {
  TargetSpec s;
  s.kind = TargetSpec::kDots;
  s.cols = 15;
  s.rows = 11;
  s.pitch_px = 28;
  s.feature_px = 6;
  s.origin_x = 0.5 * kW + 0.37;  // sub-pixel placement
  s.origin_y = 0.5 * kH + 0.61;
  s.angle_rad = 0.03;
  s.bright_features = bright;
  return s;
}

cv::Mat render_uncached(const TargetSpec& spec) {
  RenderOptions ro;
  ro.supersample = 4;
  ro.noise_sigma = 2.0;
  ro.seed = 42;
  std::printf("noise seed %llu\n", static_cast<unsigned long long>(ro.seed));
  return render_target(spec, identity_lens(), kW, kH, ro);
}

// The two renders are shared by the tests (rendering dominates their time).
cv::Mat render(const TargetSpec& spec) {
  static const cv::Mat dark = render_uncached(dot_grid(false));
  static const cv::Mat bright = render_uncached(dot_grid(true));
  return (spec.bright_features ? bright : dark).clone();
}

// Every true dot matched by one detected dot within 1 px; RMS and max centroid error.
void match(const DotDetection& det, const std::vector<cv::Point2d>& truth, int* matched,
           double* rms, double* max) {
  double s2 = 0, mx = 0;
  int n = 0;
  for (const auto& t : truth) {
    double best = 1e9;
    for (const auto& d : det.dots) best = std::min(best, std::hypot(d.x - t.x, d.y - t.y));
    if (best < 1.0) {
      ++n;
      s2 += best * best;
      mx = std::max(mx, best);
    }
  }
  *matched = n;
  *rms = n ? std::sqrt(s2 / n) : 0.0;
  *max = mx;
}

TEST(DotsDetect, CentroidsAreSubPixel) {
  const TargetSpec spec = dot_grid();
  const DotDetection det = detect_dots(render(spec));
  std::printf("%s\n", det.describe().c_str());
  EXPECT_EQ(det.polarity, DotPolarity::kDark);
  EXPECT_EQ(det.dots.size(), 165u);
  int n = 0;
  double rms = 0, mx = 0;
  match(det, target_features_distorted(spec, identity_lens()), &n, &rms, &mx);
  std::printf("matched %d, centroid error rms %.4f max %.4f px\n", n, rms, mx);
  EXPECT_EQ(n, 165);
  EXPECT_LT(rms, 0.03);
  EXPECT_LT(mx, 0.10);
  EXPECT_NEAR(det.pitch, 28.0, 0.5);
  EXPECT_NEAR(det.median_area, CV_PI * 36, 0.2 * CV_PI * 36);
}

TEST(DotsDetect, NormalizesNonUniformIllumination) {
  const TargetSpec spec = dot_grid();
  cv::Mat img = render(spec);
  // Illumination falling from 100 % on the right to 35 % on the left, and a vignette.
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const double r2 =
          (std::pow(x - 0.5 * kW, 2) + std::pow(y - 0.5 * kH, 2)) / (0.25 * (kW * kW + kH * kH));
      const double gain = (0.35 + 0.65 * x / (kW - 1.0)) * (1.0 - 0.3 * r2);
      img.at<std::uint8_t>(y, x) =
          cv::saturate_cast<std::uint8_t>(img.at<std::uint8_t>(y, x) * gain);
    }
  }
  const DotDetection det = detect_dots(img);
  std::printf("%s\n", det.describe().c_str());
  int n = 0;
  double rms = 0, mx = 0;
  match(det, target_features_distorted(spec, identity_lens()), &n, &rms, &mx);
  std::printf("matched %d, centroid error rms %.4f max %.4f px\n", n, rms, mx);
  EXPECT_EQ(det.dots.size(), 165u);
  EXPECT_EQ(n, 165);
  EXPECT_LT(rms, 0.04);
  EXPECT_LT(mx, 0.15);
}

TEST(DotsDetect, BrightDotsAreFoundWithAutoPolarity) {
  const TargetSpec spec = dot_grid(true);
  const DotDetection det = detect_dots(render(spec));
  EXPECT_EQ(det.polarity, DotPolarity::kBright);
  int n = 0;
  double rms = 0, mx = 0;
  match(det, target_features_distorted(spec, identity_lens()), &n, &rms, &mx);
  EXPECT_EQ(n, 165);
  EXPECT_LT(rms, 0.03);
}

TEST(DotsDetect, SixteenBitFloatAndColourImagesGiveTheSameDots) {
  const cv::Mat img8 = render(dot_grid());
  const DotDetection ref = detect_dots(img8);
  cv::Mat img16, img32, bgr;
  img8.convertTo(img16, CV_16U, 257.0);
  img8.convertTo(img32, CV_32F, 1.0 / 255.0);
  cv::cvtColor(img8, bgr, cv::COLOR_GRAY2BGR);
  for (const cv::Mat* m : {&img16, &img32, &bgr}) {
    const DotDetection det = detect_dots(*m);
    ASSERT_EQ(det.dots.size(), ref.dots.size())
        << "depth " << m->depth() << ", channels " << m->channels();
    for (std::size_t i = 0; i < det.dots.size(); ++i) {
      EXPECT_NEAR(det.dots[i].x, ref.dots[i].x, 0.02);
      EXPECT_NEAR(det.dots[i].y, ref.dots[i].y, 0.02);
    }
  }
}

TEST(DotsDetect, GivenThresholdIsUsed) {
  DotDetectOptions o;
  o.threshold = 0.4;
  const DotDetection det = detect_dots(render(dot_grid()), o);
  EXPECT_FALSE(det.otsu);
  EXPECT_DOUBLE_EQ(det.threshold, 0.4);
  EXPECT_EQ(det.dots.size(), 165u);
  EXPECT_NE(det.describe().find("contrast threshold 0.4 given"), std::string::npos)
      << det.describe();
}

TEST(DotsDetect, RejectsWrongSizeWrongShapeAndIsolatedBlobs) {
  cv::Mat img(kH, kW, CV_8UC1, cv::Scalar(230));
  std::vector<cv::Point> grid;
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 14; ++c) grid.emplace_back(40 + 28 * c, 40 + 28 * r);
  }
  const cv::Point big = grid[3 * 14 + 5], flat = grid[6 * 14 + 9], lone(455, 330);
  for (const auto& p : grid) {
    if (p == big) {
      cv::circle(img, p, 10, cv::Scalar(30), cv::FILLED, cv::LINE_AA);
    } else if (p == flat) {
      cv::ellipse(img, p, {9, 4}, 30.0, 0, 360, cv::Scalar(30), cv::FILLED, cv::LINE_AA);
    } else {
      cv::circle(img, p, 6, cv::Scalar(30), cv::FILLED, cv::LINE_AA);
    }
  }
  cv::circle(img, lone, 6, cv::Scalar(30), cv::FILLED, cv::LINE_AA);
  const DotDetection det = detect_dots(img);
  std::printf("%s\n", det.describe().c_str());
  EXPECT_EQ(det.dots.size(), 138u);
  EXPECT_GE(det.rejected_size, 1);
  EXPECT_GE(det.rejected_shape, 1);
  EXPECT_EQ(det.rejected_misplaced, 1);
  for (const auto& d : det.dots) {
    for (const cv::Point& bad : {big, flat, lone}) {
      EXPECT_GT(std::hypot(d.x - bad.x, d.y - bad.y), 3.0) << "kept the blob at " << bad;
    }
  }
}

TEST(DotsDetect, BlankImageGivesNoDots) {
  const cv::Mat blank(kH, kW, CV_8UC1, cv::Scalar(128));
  const DotDetection det = detect_dots(blank);
  EXPECT_TRUE(det.dots.empty());
  EXPECT_NE(det.describe().find("contrast threshold"), std::string::npos);
  EXPECT_NE(det.describe().find("480x360"), std::string::npos);
}

TEST(DotsDetect, BackgroundOfAGradientIsFlatContrast) {
  cv::Mat img(kH, kW, CV_8UC1);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x)
      img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(40 + x / 4 + y / 5);
  }
  DotPolarity resolved = DotPolarity::kAuto;
  const cv::Mat c = normalize_background(img, BackgroundSpec::low_pass(24.0), DotPolarity::kDark,
                                         0.15, &resolved);
  double lo = 0, hi = 0;
  cv::minMaxLoc(c, &lo, &hi);
  EXPECT_EQ(resolved, DotPolarity::kDark);
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 0.02);
}

TEST(DotsDetect, OtsuSplitsABimodalHistogram) {
  // Classes at bins 1-2 and 7-8 (width 0.1): the first best split is after bin 2.
  EXPECT_DOUBLE_EQ(otsu_threshold({0, 10, 10, 0, 0, 0, 0, 5, 5, 0}, 0.1), 0.30000000000000004);
  EXPECT_EQ(otsu_threshold({}, 0.1), 0.0);
}

TEST(DotsDetect, PointIndexQueries) {
  const std::vector<cv::Point2d> pts = {{0, 0}, {3, 4}, {10, 0}};
  const PointIndex index(pts, 4.0);
  EXPECT_EQ(index.nearest({9, 1}, 3.0), 2);
  EXPECT_EQ(index.nearest({9, 1}, 1.0), -1);
  EXPECT_EQ(index.nearest({0, 0}, 6.0, 0), 1);
  std::vector<int> w = index.within({0, 0}, 5.0);
  std::sort(w.begin(), w.end());
  EXPECT_EQ(w, (std::vector<int>{0, 1}));
  // Nearest-neighbour distances 5, 5 and sqrt(65): the median is 5.
  EXPECT_DOUBLE_EQ(median_nearest_distance(pts), 5.0);
  EXPECT_EQ(median_nearest_distance({{1, 1}}), 0.0);
}

}  // namespace
}  // namespace ldc

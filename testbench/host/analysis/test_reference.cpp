// SPDX-License-Identifier: Apache-2.0
// Double bilinear reference: hand-computed taps, borders, NaN, and agreement with cv::remap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

#include "host/analysis/reference.h"
#include "host/util/error.h"

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// 3x3 mono image, deliberately not linear so swapped taps or swapped fx/fy change the result.
//   10  20  30
//   40  90  60
//   70  80 200
cv::Mat image3x3() {
  return (cv::Mat_<std::uint8_t>(3, 3) << 10, 20, 30, 40, 90, 60, 70, 80, 200);
}

double remap_one(const cv::Mat& src, double x, double y, double border) {
  ldc::DenseMap m(1, 1);
  m.x[0] = x;
  m.y[0] = y;
  const cv::Mat r = ldc::reference_remap(src, m, border);
  EXPECT_EQ(r.type(), CV_64FC1);
  return r.at<double>(0, 0);
}

TEST(ReferenceRemap, HandComputedAllFourWindowParities) {
  const cv::Mat src = image3x3();
  // (0.25, 0.75): x0=0, y0=0; weights .1875 .0625 / .5625 .1875 on 10 20 / 40 90.
  EXPECT_DOUBLE_EQ(remap_one(src, 0.25, 0.75, 0.0), 42.5);
  // (1.5, 0.25): x0=1, y0=0; weights .375 .375 / .125 .125 on 20 30 / 90 60.
  EXPECT_DOUBLE_EQ(remap_one(src, 1.5, 0.25, 0.0), 37.5);
  // (0.5, 1.25): x0=0, y0=1; weights .375 .375 / .125 .125 on 40 90 / 70 80.
  EXPECT_DOUBLE_EQ(remap_one(src, 0.5, 1.25, 0.0), 67.5);
  // (1.75, 1.5): x0=1, y0=1; weights .125 .375 / .125 .375 on 90 60 / 80 200.
  EXPECT_DOUBLE_EQ(remap_one(src, 1.75, 1.5, 0.0), 118.75);
}

TEST(ReferenceRemap, IntegerCoordinatesReturnThePixel) {
  const cv::Mat src = image3x3();
  EXPECT_DOUBLE_EQ(remap_one(src, 0.0, 0.0, 100.0), 10.0);
  EXPECT_DOUBLE_EQ(remap_one(src, 1.0, 2.0, 100.0), 80.0);
  // The last pixel: taps x0+1 / y0+1 are outside but carry weight 0.
  EXPECT_DOUBLE_EQ(remap_one(src, 2.0, 2.0, 100.0), 200.0);
}

TEST(ReferenceRemap, TapsOutsideBlendWithBorder) {
  const cv::Mat src = image3x3();
  // x0 = -1: .5 border + .5 p(0,0).
  EXPECT_DOUBLE_EQ(remap_one(src, -0.5, 0.0, 100.0), 55.0);
  // (2.5, 2.5): only p(2,2) inside with weight .25.
  EXPECT_DOUBLE_EQ(remap_one(src, 2.5, 2.5, 100.0), 125.0);
  // (2.9, 0): .1 p(2,0) + .9 border.
  EXPECT_NEAR(remap_one(src, 2.9, 0.0, 100.0), 93.0, 1e-12);
  // y0 = -1, fy = .75: .25 border + .75 p(1,0).
  EXPECT_DOUBLE_EQ(remap_one(src, 1.0, -0.25, 100.0), 40.0);
  // (-0.5, -0.5): only p(0,0) inside, weight .25.
  EXPECT_DOUBLE_EQ(remap_one(src, -0.5, -0.5, 100.0), 77.5);
}

TEST(ReferenceRemap, FarOutsideAndNonFiniteGiveBorder) {
  const cv::Mat src = image3x3();
  EXPECT_DOUBLE_EQ(remap_one(src, -1.0, 1.0, 100.0), 100.0);  // all weight on column -1
  EXPECT_DOUBLE_EQ(remap_one(src, -1.25, 1.0, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(remap_one(src, 3.0, 1.0, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(remap_one(src, 1.0, 3.0, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(remap_one(src, 1e300, -1e300, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(remap_one(src, kNan, 1.0, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(remap_one(src, 1.0, kNan, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(remap_one(src, std::numeric_limits<double>::infinity(), 1.0, 7.0), 7.0);
}

TEST(ReferenceRemap, ThreeChannelsAndShape) {
  cv::Mat src(2, 2, CV_8UC3);
  src.at<cv::Vec3b>(0, 0) = cv::Vec3b(0, 10, 200);
  src.at<cv::Vec3b>(0, 1) = cv::Vec3b(100, 20, 0);
  src.at<cv::Vec3b>(1, 0) = cv::Vec3b(40, 30, 0);
  src.at<cv::Vec3b>(1, 1) = cv::Vec3b(80, 40, 0);
  ldc::DenseMap m(2, 3);  // 2 wide, 3 high
  for (std::size_t i = 0; i < m.x.size(); ++i) m.x[i] = m.y[i] = kNan;
  m.x[m.index(1, 2)] = 0.25;
  m.y[m.index(1, 2)] = 0.5;
  const cv::Mat r = ldc::reference_remap(src, m, 9.0);
  ASSERT_EQ(r.type(), CV_64FC3);
  ASSERT_EQ(r.rows, 3);
  ASSERT_EQ(r.cols, 2);
  // Weights .375 .125 / .375 .125.
  const cv::Vec3d p = r.at<cv::Vec3d>(2, 1);
  EXPECT_DOUBLE_EQ(p[0], 0.375 * 0 + 0.125 * 100 + 0.375 * 40 + 0.125 * 80);  // 37.5
  EXPECT_DOUBLE_EQ(p[1], 0.375 * 10 + 0.125 * 20 + 0.375 * 30 + 0.125 * 40);  // 22.5
  EXPECT_DOUBLE_EQ(p[2], 75.0);
  EXPECT_EQ(r.at<cv::Vec3d>(0, 0), cv::Vec3d(9.0, 9.0, 9.0));
}

TEST(ReferenceRemap, SixteenBit) {
  const cv::Mat src = (cv::Mat_<std::uint16_t>(2, 2) << 0, 65535, 1000, 3000);
  EXPECT_DOUBLE_EQ(remap_one(src, 0.5, 0.5, 0.0), 17383.75);
  EXPECT_DOUBLE_EQ(remap_one(src, 1.0, 0.0, 0.0), 65535.0);
}

TEST(ReferenceRemap, RejectsBadInput) {
  ldc::DenseMap m(1, 1);
  EXPECT_THROW(ldc::reference_remap(cv::Mat(2, 2, CV_32FC1, cv::Scalar(0)), m, 0.0), ldc::Error);
  EXPECT_THROW(ldc::reference_remap(cv::Mat(2, 2, CV_8UC4, cv::Scalar(0)), m, 0.0), ldc::Error);
  EXPECT_THROW(ldc::reference_remap(cv::Mat(), m, 0.0), ldc::Error);
  ldc::DenseMap bad(2, 2);
  bad.x.pop_back();
  EXPECT_THROW(ldc::reference_remap(image3x3(), bad, 0.0), ldc::Error);
}

TEST(ReferenceRemap, RoundReferenceHalfUpAndClamp) {
  const cv::Mat ref = (cv::Mat_<double>(1, 5) << -3.0, 0.5, 1.49, 254.5, 300.0);
  const cv::Mat r = ldc::round_reference(ref, CV_8U, 255);
  ASSERT_EQ(r.type(), CV_8UC1);
  EXPECT_EQ(r.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(r.at<std::uint8_t>(0, 1), 1);
  EXPECT_EQ(r.at<std::uint8_t>(0, 2), 1);
  EXPECT_EQ(r.at<std::uint8_t>(0, 3), 255);
  EXPECT_EQ(r.at<std::uint8_t>(0, 4), 255);
  const cv::Mat r10 = ldc::round_reference(ref, CV_16U, 1023);
  EXPECT_EQ(r10.at<std::uint16_t>(0, 4), 300);
  EXPECT_THROW(ldc::round_reference(ref, CV_8U, 256), ldc::Error);
}

// Against cv::remap (CV_32FC1 maps, INTER_LINEAR, BORDER_CONSTANT). OpenCV rounds each coordinate
// to 1/32 px (cvRound: to nearest, ties to even) and uses Q15 weights summing to 1, then rounds
// half up. So cv::remap equals round_half_up(ref_q) up to the Q15 weight error (4 taps x 255 x a
// few 2^-15, well under 0.1), where ref_q is our reference at the quantized coordinates: at most
// 1 apart. Separately, ref and ref_q differ by at most (|dx| + |dy|) * 255 (|dx|, |dy| <= 1/64),
// the bilinear interpolant being Lipschitz per axis with the largest step between neighbouring
// taps, so |cv - ref| <= 0.5 + (|dx| + |dy|) * 255 + the weight error.
void compare_with_opencv(int type, unsigned seed) {
  SCOPED_TRACE("seed " + std::to_string(seed) + ", type " + std::to_string(type));
  std::mt19937 rng(seed);
  const int sw = 64, sh = 48, dw = 80, dh = 60;
  cv::Mat src(sh, sw, type);
  cv::randu(src, cv::Scalar::all(0), cv::Scalar::all(256));
  std::uniform_real_distribution<float> ux(-2.5f, static_cast<float>(sw) + 1.5f);
  std::uniform_real_distribution<float> uy(-2.5f, static_cast<float>(sh) + 1.5f);
  cv::Mat mx(dh, dw, CV_32FC1), my(dh, dw, CV_32FC1);
  ldc::DenseMap exact(dw, dh), quant(dw, dh);
  for (int v = 0; v < dh; ++v) {
    for (int u = 0; u < dw; ++u) {
      const float x = ux(rng), y = uy(rng);
      mx.at<float>(v, u) = x;
      my.at<float>(v, u) = y;
      const std::size_t i = exact.index(u, v);
      exact.x[i] = x;
      exact.y[i] = y;
      quant.x[i] = std::nearbyint(static_cast<double>(x) * 32.0) / 32.0;
      quant.y[i] = std::nearbyint(static_cast<double>(y) * 32.0) / 32.0;
    }
  }
  const double border = 37.0;
  cv::Mat cv_out;
  cv::remap(src, cv_out, mx, my, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(border));
  const cv::Mat ref = ldc::reference_remap(src, exact, border);
  const cv::Mat ref_q = ldc::reference_remap(src, quant, border);
  const int ch = src.channels();
  int failures = 0;
  std::size_t exact_matches = 0, samples = 0;
  for (int v = 0; v < dh; ++v) {
    for (int u = 0; u < dw; ++u) {
      const std::size_t i = exact.index(u, v);
      const double shift = std::fabs(exact.x[i] - quant.x[i]) + std::fabs(exact.y[i] - quant.y[i]);
      for (int c = 0; c < ch; ++c) {
        const double rq = ref_q.ptr<double>(v)[u * ch + c];
        const double r = ref.ptr<double>(v)[u * ch + c];
        const int got = cv_out.ptr<std::uint8_t>(v)[u * ch + c];
        const double rounded = std::floor(rq + 0.5);
        ++samples;
        if (got == static_cast<int>(rounded)) ++exact_matches;
        const bool bad = std::fabs(got - rounded) > 1.0 ||
                         std::fabs(r - rq) > shift * 255.0 + 1e-9 ||
                         std::fabs(got - r) > 0.5 + shift * 255.0 + 0.1;
        if (bad) {
          if (++failures <= 10) {
            ADD_FAILURE() << "(u, v, c) = (" << u << ", " << v << ", " << c << ") src ("
                          << exact.x[i] << ", " << exact.y[i] << "): cv " << got << " ref_q " << rq
                          << " ref " << r;
          }
        }
      }
    }
  }
  EXPECT_EQ(failures, 0);
  // The Q15 weight error only matters within ~0.03 of a .5 fraction: nearly all samples agree
  // (all of them for these seeds).
  EXPECT_GT(static_cast<double>(exact_matches), 0.99 * static_cast<double>(samples));
}

TEST(ReferenceRemap, AgreesWithOpenCvMono) {
  compare_with_opencv(CV_8UC1, 20240501u);
}

TEST(ReferenceRemap, AgreesWithOpenCvRgb) {
  compare_with_opencv(CV_8UC3, 7u);
}

}  // namespace

// SPDX-License-Identifier: Apache-2.0
// Pixel and coordinate error statistics on hand-made arrays with hand-computed expectations.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "host/lens/error_stats.h"
#include "host/util/error.h"

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(PixelErrorStats, MonoHandComputed) {
  const cv::Mat out = (cv::Mat_<std::uint8_t>(2, 2) << 10, 20, 30, 255);
  const cv::Mat ref = (cv::Mat_<double>(2, 2) << 10.4, 19.5, 32.0, 256.7);
  const ldc::PixelErrorStats s = ldc::pixel_error_stats(out, ref, 255);
  EXPECT_EQ(s.samples, 4u);
  EXPECT_DOUBLE_EQ(s.max_abs, 2.0);
  EXPECT_NEAR(s.mean_abs, (0.4 + 0.5 + 2.0 + 1.7) / 4.0, 1e-12);
  // round_half_up: 10, 20 (19.5 -> 20), 32, 257 -> clamped 255.
  EXPECT_EQ(s.not_correctly_rounded, 1u);
  EXPECT_DOUBLE_EQ(s.frac_not_correctly_rounded, 0.25);
  EXPECT_EQ(s.histogram[0], 3u);
  EXPECT_EQ(s.histogram[1], 0u);
  EXPECT_EQ(s.histogram[2], 1u);
  EXPECT_EQ(s.histogram[3], 0u);
  EXPECT_EQ(s.worst_u, 0);
  EXPECT_EQ(s.worst_v, 1);
  EXPECT_EQ(s.worst_channel, 0);
}

TEST(PixelErrorStats, RoundHalfUpAndClampLow) {
  // ref 2.5 -> 3 (half up, not to even); -0.5 -> 0; -0.6 -> -1 clamped 0; 3.4999 -> 3.
  const cv::Mat out = (cv::Mat_<std::uint8_t>(1, 4) << 2, 0, 0, 3);
  const cv::Mat ref = (cv::Mat_<double>(1, 4) << 2.5, -0.5, -0.6, 3.4999);
  const ldc::PixelErrorStats s = ldc::pixel_error_stats(out, ref, 255);
  EXPECT_EQ(s.histogram[0], 3u);
  EXPECT_EQ(s.histogram[1], 1u);
  EXPECT_EQ(s.not_correctly_rounded, 1u);
  EXPECT_DOUBLE_EQ(s.max_abs, 0.6);
  EXPECT_EQ(s.worst_u, 2);
}

TEST(PixelErrorStats, ThreeChannelsCountedSeparately) {
  cv::Mat out(1, 2, CV_8UC3);
  out.at<cv::Vec3b>(0, 0) = cv::Vec3b(1, 2, 3);
  out.at<cv::Vec3b>(0, 1) = cv::Vec3b(100, 101, 102);
  cv::Mat ref(1, 2, CV_64FC3);
  ref.at<cv::Vec3d>(0, 0) = cv::Vec3d(1.0, 2.0, 7.0);        // |diff| 0, 0, 4
  ref.at<cv::Vec3d>(0, 1) = cv::Vec3d(101.0, 103.0, 102.0);  // |diff| 1, 2, 0
  const ldc::PixelErrorStats s = ldc::pixel_error_stats(out, ref, 255);
  EXPECT_EQ(s.samples, 6u);
  EXPECT_EQ(s.histogram[0], 3u);
  EXPECT_EQ(s.histogram[1], 1u);
  EXPECT_EQ(s.histogram[2], 1u);
  EXPECT_EQ(s.histogram[3], 1u);
  EXPECT_EQ(s.not_correctly_rounded, 3u);
  EXPECT_DOUBLE_EQ(s.frac_not_correctly_rounded, 0.5);
  EXPECT_DOUBLE_EQ(s.max_abs, 4.0);
  EXPECT_DOUBLE_EQ(s.mean_abs, 7.0 / 6.0);
  EXPECT_EQ(s.worst_u, 0);
  EXPECT_EQ(s.worst_v, 0);
  EXPECT_EQ(s.worst_channel, 2);
}

TEST(PixelErrorStats, SixteenBitWithTenBitRange) {
  const cv::Mat out = (cv::Mat_<std::uint16_t>(1, 3) << 1023, 0, 512);
  const cv::Mat ref = (cv::Mat_<double>(1, 3) << 1030.0, 0.2, 512.5);
  const ldc::PixelErrorStats s = ldc::pixel_error_stats(out, ref, 1023);
  // 1030 rounds to 1030, clamped to max_value 1023: correct. 512.5 -> 513: off by one.
  EXPECT_EQ(s.histogram[0], 2u);
  EXPECT_EQ(s.histogram[1], 1u);
  EXPECT_DOUBLE_EQ(s.max_abs, 7.0);
  EXPECT_NEAR(s.mean_abs, (7.0 + 0.2 + 0.5) / 3.0, 1e-12);
}

TEST(PixelErrorStats, EmptyImagesGiveZeros) {
  const ldc::PixelErrorStats s =
      ldc::pixel_error_stats(cv::Mat(0, 0, CV_8UC1), cv::Mat(0, 0, CV_64FC1), 255);
  EXPECT_EQ(s.samples, 0u);
  EXPECT_EQ(s.frac_not_correctly_rounded, 0.0);
  EXPECT_EQ(s.worst_u, -1);
}

TEST(PixelErrorStats, RejectsMismatches) {
  const cv::Mat out(2, 2, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(ldc::pixel_error_stats(out, cv::Mat(2, 3, CV_64FC1, cv::Scalar(0)), 255),
               ldc::Error);
  EXPECT_THROW(ldc::pixel_error_stats(out, cv::Mat(2, 2, CV_32FC1, cv::Scalar(0)), 255),
               ldc::Error);
  EXPECT_THROW(ldc::pixel_error_stats(out, cv::Mat(2, 2, CV_64FC3, cv::Scalar(0)), 255),
               ldc::Error);
  EXPECT_THROW(ldc::pixel_error_stats(out, cv::Mat(2, 2, CV_64FC1, cv::Scalar(0)), 256),
               ldc::Error);
  EXPECT_THROW(ldc::pixel_error_stats(cv::Mat(2, 2, CV_32FC1, cv::Scalar(0)),
                                      cv::Mat(2, 2, CV_64FC1, cv::Scalar(0)), 255),
               ldc::Error);
  cv::Mat ref(2, 2, CV_64FC1, cv::Scalar(0));
  ref.at<double>(1, 0) = kNan;
  try {
    ldc::pixel_error_stats(out, ref, 255);
    FAIL() << "expected ldc::Error";
  } catch (const ldc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("(0, 1)"), std::string::npos) << e.what();
  }
}

ldc::DenseMap map_of(int w, int h, std::initializer_list<double> xy) {
  ldc::DenseMap m(w, h);
  std::size_t i = 0;
  auto it = xy.begin();
  while (it != xy.end()) {
    m.x[i] = *it++;
    m.y[i] = *it++;
    ++i;
  }
  return m;
}

TEST(CoordErrorStats, SkipsInvalidExactPixels) {
  const ldc::DenseMap exact = map_of(3, 1, {0.0, 0.0, 1.0, 1.0, kNan, kNan});
  const ldc::DenseMap approx = map_of(3, 1, {0.3, 0.4, 1.0, 1.0, 5.0, 5.0});
  const ldc::CoordErrorStats s = ldc::coord_error_stats(exact, approx);
  EXPECT_EQ(s.count, 2u);
  EXPECT_DOUBLE_EQ(s.max, 0.5);
  EXPECT_DOUBLE_EQ(s.mean, 0.25);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(0.125));
  EXPECT_EQ(s.worst_u, 0);
  EXPECT_EQ(s.worst_v, 0);
}

TEST(CoordErrorStats, NanApproxIsInfiniteErrorAndReported) {
  const ldc::DenseMap exact = map_of(2, 2, {0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0});
  const ldc::DenseMap approx = map_of(2, 2, {0.0, 0.0, 1.0, 0.0, 0.0, kNan, 1.0, 2.0});
  const ldc::CoordErrorStats s = ldc::coord_error_stats(exact, approx);
  EXPECT_EQ(s.count, 4u);
  EXPECT_EQ(s.max, kInf);
  EXPECT_EQ(s.mean, kInf);
  EXPECT_EQ(s.rms, kInf);
  EXPECT_EQ(s.worst_u, 0);
  EXPECT_EQ(s.worst_v, 1);
}

TEST(CoordErrorStats, WorstIsFirstPixelReachingMax) {
  const ldc::DenseMap exact = map_of(3, 1, {0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  const ldc::DenseMap approx = map_of(3, 1, {0.0, 0.0, 3.0, 4.0, 0.0, -5.0});
  const ldc::CoordErrorStats s = ldc::coord_error_stats(exact, approx);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_EQ(s.worst_u, 1);
  EXPECT_DOUBLE_EQ(s.mean, 10.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(50.0 / 3.0));
}

TEST(CoordErrorStats, InSourceWindowIsInclusiveMinusOneToSize) {
  // Source 4 x 3: window [-1, 4] x [-1, 3].
  const ldc::DenseMap exact =
      map_of(6, 1, {-1.0, -1.0, 4.0, 3.0, -1.01, 0.0, 4.01, 0.0, 0.0, 3.01, 2.0, -1.5});
  const ldc::DenseMap approx =
      map_of(6, 1, {-1.0, -0.5, 4.0, 3.25, 9.0, 9.0, 9.0, 9.0, 9.0, 9.0, 9.0, 9.0});
  const ldc::CoordErrorStats s = ldc::coord_error_stats_in_source(exact, approx, 4, 3);
  EXPECT_EQ(s.count, 2u);
  EXPECT_DOUBLE_EQ(s.max, 0.5);
  EXPECT_EQ(s.worst_u, 0);
  EXPECT_DOUBLE_EQ(s.mean, 0.375);
  const ldc::CoordErrorStats all = ldc::coord_error_stats(exact, approx);
  EXPECT_EQ(all.count, 6u);
}

TEST(CoordErrorStats, EmptyAndMismatched) {
  const ldc::DenseMap exact = map_of(1, 1, {kNan, kNan});
  const ldc::CoordErrorStats s = ldc::coord_error_stats(exact, map_of(1, 1, {0.0, 0.0}));
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.max, 0.0);
  EXPECT_EQ(s.worst_u, -1);
  EXPECT_THROW(ldc::coord_error_stats(ldc::DenseMap(2, 1), ldc::DenseMap(1, 2)), ldc::Error);
  EXPECT_THROW(ldc::coord_error_stats_in_source(ldc::DenseMap(1, 1), ldc::DenseMap(1, 1), 0, 4),
               ldc::Error);
}

}  // namespace

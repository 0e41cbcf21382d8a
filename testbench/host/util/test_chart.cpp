// SPDX-License-Identifier: Apache-2.0
// Chart helpers: tick steps, tick decimals, number labels and dashed lines (hand-computed values).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <string>

#include "host/util/chart.h"

namespace {

TEST(Chart, NiceStepIsOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(ldc::chart_nice_step(100.0, 8), 20.0);  // raw 12.5 -> 2 x 10
  EXPECT_DOUBLE_EQ(ldc::chart_nice_step(1.0, 5), 0.2);     // raw 0.2 -> 2 x 0.1
  EXPECT_DOUBLE_EQ(ldc::chart_nice_step(0.37, 5), 0.1);    // raw 0.074 -> 10 x 0.01
  EXPECT_DOUBLE_EQ(ldc::chart_nice_step(40.0, 8), 5.0);    // raw 5 -> 5 x 1
  EXPECT_DOUBLE_EQ(ldc::chart_nice_step(7.0, 0), 10.0);    // target < 1 counts as 1
}

TEST(Chart, DecimalsShowTheStep) {
  EXPECT_EQ(ldc::chart_decimals(20.0), 0);
  EXPECT_EQ(ldc::chart_decimals(1.0), 0);
  EXPECT_EQ(ldc::chart_decimals(0.5), 1);
  EXPECT_EQ(ldc::chart_decimals(0.1), 1);
  EXPECT_EQ(ldc::chart_decimals(0.05), 2);
  EXPECT_EQ(ldc::chart_number(3.14159, 2), "3.14");
  EXPECT_EQ(ldc::chart_number(200.0, 0), "200");
}

TEST(Chart, DashedLineDrawsEightOfEverySixteenPixels) {
  cv::Mat img(3, 40, CV_8UC3, cv::Scalar(0, 0, 0));
  ldc::chart_dashed_hline(img, 1, 0, 20, cv::Scalar(255, 255, 255));
  const std::string expect = "111111111.......11111...................";
  std::string got;
  for (int x = 0; x < img.cols; ++x) got += img.at<cv::Vec3b>(1, x)[0] == 255 ? '1' : '.';
  EXPECT_EQ(got, expect);
  for (int x = 0; x < img.cols; ++x) {
    EXPECT_EQ(img.at<cv::Vec3b>(0, x)[0], 0) << "row 0, x " << x;
    EXPECT_EQ(img.at<cv::Vec3b>(2, x)[0], 0) << "row 2, x " << x;
  }
}

TEST(Chart, TextIsDrawnAndMeasured) {
  const cv::Size s = ldc::chart_text_size("123", 0.5);
  EXPECT_GT(s.width, 0);
  EXPECT_GT(s.height, 0);
  cv::Mat img(40, 80, CV_8UC3, cv::Scalar(0, 0, 0));
  ldc::chart_text(img, "123", {5, 30}, 0.5, cv::Scalar(255, 255, 255));
  EXPECT_GT(cv::countNonZero(img.reshape(1)), 0);
}

}  // namespace

// SPDX-License-Identifier: Apache-2.0
// HLS tone stage and statistics block (hls/ldc_tone.h, hls/ldc_stats.h) through the C-simulation
// driver: statistics registers bit-exact against the host's direct NIQ scan (an independent
// per-block implementation), every output pixel against the host table lookup, double buffering.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "hls/ldc_stats.h"
#include "hls/ldc_tone.h"
#include "host/analysis/niq.h"
#include "host/sim/tone_model.h"
#include "host/util/error.h"

namespace {

using ldc::HlsToneModel;
using ldc::PixelKind;

// Every register against the host's LumaStats; prints the first differing histogram bins.
void expect_stats_equal(const ldc::ToneStatsRegisters& hw, const ldc::LumaStats& host) {
  EXPECT_EQ(hw.pixels, host.pixels);
  EXPECT_EQ(hw.sum_luma10, host.sum_luma10);
  EXPECT_EQ(hw.min_luma10, host.min_luma10);
  EXPECT_EQ(hw.max_luma10, host.max_luma10);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(hw.contrast_sum10[i], host.block_contrast_sum10[i]) << "block " << i;
    EXPECT_EQ(hw.block_count[i], host.block_count[i]) << "block " << i;
  }
  ASSERT_EQ(hw.histogram.size(), host.histogram.size());
  int shown = 0;
  for (std::size_t k = 0; k < hw.histogram.size() && shown < 5; ++k)
    if (hw.histogram[k] != host.histogram[k]) {
      ADD_FAILURE() << "histogram bin " << k << ": hw " << hw.histogram[k] << " host "
                    << host.histogram[k];
      ++shown;
    }
}

// Every pixel; prints the first mismatches with coordinates.
void expect_images_equal(const cv::Mat& got, const cv::Mat& want) {
  ASSERT_EQ(got.type(), want.type());
  ASSERT_EQ(got.size(), want.size());
  const cv::Mat g = got.reshape(1), w = want.reshape(1);
  int shown = 0;
  long long diff = 0;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const int a = g.depth() == CV_8U ? g.at<std::uint8_t>(r, c) : g.at<std::uint16_t>(r, c);
      const int b = w.depth() == CV_8U ? w.at<std::uint8_t>(r, c) : w.at<std::uint16_t>(r, c);
      if (a != b) {
        ++diff;
        if (shown++ < 5)
          ADD_FAILURE() << "pixel (" << c / got.channels() << ", " << r << ") channel "
                        << c % got.channels() << ": got " << a << " want " << b;
      }
    }
  EXPECT_EQ(diff, 0) << "differing samples";
}

cv::Mat random_image(int rows, int cols, int type, int max_value, unsigned seed) {
  std::printf("random image %dx%d type %d seed %u\n", cols, rows, type, seed);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, max_value);
  cv::Mat m(rows, cols, type);
  cv::Mat f = m.reshape(1);
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.cols; ++c) {
      if (m.depth() == CV_8U)
        f.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(d(rng));
      else
        f.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(d(rng));
    }
  return m;
}

TEST(StatsBlock, DivideByTenIsExactOverTheTwelveBitRange) {
  using S = ldc::LumaStatsBlock<ldc::PixelMono12>;
  for (int v = 0; v <= 40950; ++v)
    ASSERT_EQ(S::luma_code(S::Luma10(v)).to_int(), (v + 5) / 10) << "luma10 " << v;
}

TEST(StatsBlock, RegistersEqualHostNiqMono12OddSize) {
  const cv::Mat img = random_image(29, 37, CV_16UC1, 4095, 7u);
  HlsToneModel m(PixelKind::kMono12, 8, false);
  const ldc::ToneRun run = m.run_frame(img, true);
  expect_stats_equal(run.stats, ldc::luma_stats(img, 12));
  EXPECT_EQ(run.stats.frames, 1u);
}

TEST(StatsBlock, RegistersEqualHostNiqRgbBaboon) {
  const std::string path = "/usr/share/doc/opencv-doc/examples/data/baboon.jpg";
  cv::Mat src = cv::imread(path, cv::IMREAD_COLOR);
  if (src.empty()) src = random_image(200, 200, CV_8UC3, 255, 11u);
  cv::resize(src, src, cv::Size(200, 200), 0, 0, cv::INTER_AREA);
  HlsToneModel m(PixelKind::kRgb8, 8, false);
  const ldc::ToneRun run = m.run_frame(src, true);
  const ldc::LumaStats host = ldc::luma_stats(src, 8);
  expect_stats_equal(run.stats, host);
  // The NIQ figures from the registers are the host's (same integers, one division).
  ldc::LumaStats from_hw = host;
  from_hw.sum_luma10 = run.stats.sum_luma10;
  from_hw.block_contrast_sum10 = run.stats.contrast_sum10;
  from_hw.block_count = run.stats.block_count;
  EXPECT_EQ(ldc::nld(from_hw), ldc::nld(host));
  for (const int b : {4, 8, 16}) EXPECT_EQ(ldc::ncd(from_hw, b), ldc::ncd_image(src, 8, b));
}

TEST(StatsBlock, InputTapReadsTheCoreInput) {
  const cv::Mat corrected = random_image(16, 24, CV_8UC1, 255, 21u);
  const cv::Mat input = random_image(20, 33, CV_8UC1, 100, 22u);
  HlsToneModel m(PixelKind::kMono8, 8, false);
  const ldc::ToneRun run = m.run_frame(corrected, true, true, input);
  expect_stats_equal(run.stats, ldc::luma_stats(input, 8));
}

TEST(ToneStage, CurveAppliedToEveryPixel12To8) {
  const cv::Mat img = random_image(17, 40, CV_16UC1, 4095, 31u);
  const ldc::ToneCurve c = ldc::standard_tone_curve("srgb", 12, 8);
  HlsToneModel m(PixelKind::kMono12, 8, false);
  m.write_table(0, c.table);
  m.commit();
  const ldc::ToneRun run = m.run_frame(img, false);
  expect_images_equal(run.image, ldc::apply_tone_curve(img, c));
  expect_stats_equal(run.stats, ldc::luma_stats(img, 12));  // tapped before the LUT
}

TEST(ToneStage, PerChannelTablesFollowTheChannels) {
  const cv::Mat img = random_image(8, 12, CV_8UC3, 255, 41u);
  HlsToneModel m(PixelKind::kRgb8, 10, true);
  ASSERT_EQ(m.tables(), 3);
  // Hardware table t is UG934 channel t: 0 = G, 1 = B, 2 = R. Distinct curves per channel.
  std::vector<std::uint16_t> g(256), b(256), r(256);
  for (int k = 0; k < 256; ++k) {
    g[static_cast<std::size_t>(k)] = static_cast<std::uint16_t>(k);
    b[static_cast<std::size_t>(k)] = static_cast<std::uint16_t>(1023 - k);
    r[static_cast<std::size_t>(k)] = static_cast<std::uint16_t>(4 * k);
  }
  m.write_table(0, g);
  m.write_table(1, b);
  m.write_table(2, r);
  m.commit();
  const ldc::ToneRun run = m.run_frame(img, false);
  ASSERT_EQ(run.image.type(), CV_16UC3);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);  // B, G, R
      const cv::Vec3w o = run.image.at<cv::Vec3w>(y, x);
      ASSERT_EQ(o[0], 1023 - p[0]) << "B at (" << x << ", " << y << ")";
      ASSERT_EQ(o[1], p[1]) << "G at (" << x << ", " << y << ")";
      ASSERT_EQ(o[2], 4 * p[2]) << "R at (" << x << ", " << y << ")";
    }
}

TEST(ToneStage, BypassMsbAligns) {
  const cv::Mat img = (cv::Mat_<std::uint16_t>(1, 3) << 0, 0b1010'1010'1111, 4095);
  HlsToneModel m(PixelKind::kMono12, 8, false);
  const ldc::ToneRun run = m.run_frame(img, true);
  EXPECT_EQ(run.image.at<std::uint8_t>(0, 1), 0b1010'1010);  // 12 -> 8: drop four LSBs
  EXPECT_EQ(run.image.at<std::uint8_t>(0, 2), 255);
  HlsToneModel w(PixelKind::kMono8, 10, false);
  const cv::Mat img8 = (cv::Mat_<std::uint8_t>(1, 2) << 0b1000'0001, 255);
  const ldc::ToneRun run8 = w.run_frame(img8, true);
  EXPECT_EQ(run8.image.at<std::uint16_t>(0, 0), 0b10'0000'0100);  // 8 -> 10: two zero LSBs
  EXPECT_EQ(run8.image.at<std::uint16_t>(0, 1), 1020);
}

TEST(ToneStage, DoubleBufferSwapsAtTheFrameAfterCommit) {
  const cv::Mat img = (cv::Mat_<std::uint8_t>(1, 2) << 10, 200);
  std::vector<std::uint16_t> a(256, 7), b(256, 99);
  HlsToneModel m(PixelKind::kMono8, 8, false);
  m.write_table(0, a);
  m.commit();
  EXPECT_EQ(m.run_frame(img, false).image.at<std::uint8_t>(0, 0), 7);
  m.write_table(0, b);  // shadow only: no commit yet
  EXPECT_EQ(m.run_frame(img, false).image.at<std::uint8_t>(0, 0), 7);
  m.commit();
  m.write_table(0, a);  // between COMMIT and the swap: refused and flagged
  const ldc::ToneRun run = m.run_frame(img, false);
  EXPECT_EQ(run.image.at<std::uint8_t>(0, 1), 99);
  EXPECT_NE(run.flags & ldc::kToneWriteWhilePending, 0u);
  EXPECT_EQ(run.stats.frames, 3u);
}

TEST(ToneStage, RejectsBadSetup) {
  EXPECT_THROW(HlsToneModel(PixelKind::kMono8, 13, false), ldc::Error);
  EXPECT_THROW(HlsToneModel(PixelKind::kMono8, 8, true), ldc::Error);
  HlsToneModel m(PixelKind::kMono8, 8, false);
  EXPECT_THROW(m.write_table(0, std::vector<std::uint16_t>(255, 0)), ldc::Error);
  EXPECT_THROW(m.write_table(0, std::vector<std::uint16_t>(256, 256)), ldc::Error);
  EXPECT_THROW(m.run_frame(cv::Mat(2, 2, CV_16UC1, cv::Scalar(0)), false), ldc::Error);
}

}  // namespace

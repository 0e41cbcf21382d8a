// SPDX-License-Identifier: Apache-2.0
// Cycle model of the tone stage (rtl_model/rtl_tone.h) against the HLS stage (hls/ldc_tone.h via
// host/sim/tone_model.h): every output sample and every statistics register bit-exact, with
// random input gaps and output backpressure (seeds printed), and the double-buffered table.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "host/sim/tone_model.h"
#include "rtl_model/rtl_tone.h"

namespace ldc {
namespace {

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

template <class Tone>
struct Beat {
  typename Tone::InTdata data;
  bool user, last;
};

// The frame as the core's m_axis_video beats (UG934 channel order G, B, R for RGB).
template <class Tone>
std::vector<Beat<Tone>> beats_of(const cv::Mat& img) {
  using Px = typename Tone::InPack;
  std::vector<Beat<Tone>> out;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      std::uint32_t w = 0;
      if (img.channels() == 3) {
        const cv::Vec3b p = img.at<cv::Vec3b>(v, u);
        w = p[1] | (static_cast<std::uint32_t>(p[0]) << 8) |
            (static_cast<std::uint32_t>(p[2]) << 16);
      } else if (img.depth() == CV_16U) {
        w = img.at<std::uint16_t>(v, u);
      } else {
        w = img.at<std::uint8_t>(v, u);
      }
      out.push_back(
          {Px::pack(static_cast<typename Px::Word>(w)), u == 0 && v == 0, u == img.cols - 1});
    }
  return out;
}

// Streams `frames` with random TVALID gaps and TREADY backpressure; returns the output samples
// (OutPack words, raster order) of every frame back to back.
template <class Tone>
std::vector<std::uint32_t> stream(Tone& t, const std::vector<cv::Mat>& frames, unsigned seed,
                                  int commit_at_beat = -1,
                                  const std::vector<std::uint16_t>* late_table = nullptr) {
  std::printf("stream seed %u\n", seed);
  std::mt19937 rng(seed);
  std::bernoulli_distribution valid(0.7), ready(0.6);
  std::vector<Beat<Tone>> all;
  for (const cv::Mat& f : frames) {
    const auto b = beats_of<Tone>(f);
    all.insert(all.end(), b.begin(), b.end());
  }
  std::vector<std::uint32_t> out;
  std::size_t next = 0;
  int wr = 0;
  long long guard = 0;
  const long long max_clocks = 100 * static_cast<long long>(all.size()) + 10000;
  while (out.size() < all.size() && ++guard < max_clocks) {
    t.tbl_wr_en = false;
    t.commit = false;
    if (late_table != nullptr && static_cast<int>(next) >= commit_at_beat &&
        wr <= static_cast<int>(late_table->size())) {
      if (wr < static_cast<int>(late_table->size())) {
        t.tbl_wr_en = true;
        t.tbl_wr_sel = 0;
        t.tbl_wr_addr = wr;
        t.tbl_wr_data = (*late_table)[static_cast<std::size_t>(wr)];
      } else {
        t.commit = true;
      }
      ++wr;
    }
    t.s_axis_tvalid = next < all.size() && valid(rng);
    if (t.s_axis_tvalid) {
      t.s_axis_tdata = all[next].data;
      t.s_axis_tuser = all[next].user;
      t.s_axis_tlast = all[next].last;
    }
    t.m_axis_tready = ready(rng);
    const bool in_acc = t.s_axis_tvalid && t.s_axis_tready;
    const bool out_acc = t.m_axis_tvalid && t.m_axis_tready;
    if (out_acc) out.push_back(static_cast<std::uint32_t>(Tone::unpack_out(t.m_axis_tdata)));
    t.tick();
    if (in_acc) ++next;
  }
  return out;
}

// The HLS stage's output image as OutPack words in raster order.
template <class Tone>
std::vector<std::uint32_t> words_of(const cv::Mat& img, int out_bits) {
  std::vector<std::uint32_t> w;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      if (img.channels() == 3) {
        const cv::Vec3w p =
            img.depth() == CV_8U ? cv::Vec3w(img.at<cv::Vec3b>(v, u)) : img.at<cv::Vec3w>(v, u);
        w.push_back(p[1] | (static_cast<std::uint32_t>(p[0]) << out_bits) |
                    (static_cast<std::uint32_t>(p[2]) << (2 * out_bits)));
      } else {
        w.push_back(img.depth() == CV_8U ? img.at<std::uint8_t>(v, u)
                                         : img.at<std::uint16_t>(v, u));
      }
    }
  return w;
}

template <class Tone>
void expect_equal(const std::vector<std::uint32_t>& rtl, const std::vector<std::uint32_t>& hls,
                  int width) {
  ASSERT_EQ(rtl.size(), hls.size());
  int shown = 0;
  std::size_t diff = 0;
  for (std::size_t i = 0; i < rtl.size(); ++i)
    if (rtl[i] != hls[i]) {
      ++diff;
      if (shown++ < 5)
        ADD_FAILURE() << "beat " << i << " (" << i % static_cast<std::size_t>(width) << ", "
                      << i / static_cast<std::size_t>(width) << "): rtl " << rtl[i] << " hls "
                      << hls[i];
    }
  EXPECT_EQ(diff, 0u) << "differing pixels";
}

template <class Tone>
void expect_stats_equal(const Tone& t, const ToneStatsRegisters& h) {
  EXPECT_EQ(t.result_histogram, h.histogram);
  EXPECT_EQ(t.result_sum_luma10, h.sum_luma10);
  EXPECT_EQ(t.result_min_luma10, h.min_luma10);
  EXPECT_EQ(t.result_max_luma10, h.max_luma10);
  EXPECT_EQ(t.result_contrast_sum10, h.contrast_sum10);
  EXPECT_EQ(t.result_block_count, h.block_count);
  EXPECT_EQ(t.result_pixels, h.pixels);
  EXPECT_EQ(t.result_frames, h.frames);
}

std::vector<std::uint16_t> curve(int in_bits, int out_bits, unsigned seed) {
  // A monotone random curve (a cumulative sum of random steps, clamped).
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> step(0, 3);
  std::vector<std::uint16_t> c(std::size_t{1} << in_bits);
  int v = 0;
  for (auto& e : c) {
    v = std::min(v + step(rng), (1 << out_bits) - 1);
    e = static_cast<std::uint16_t>(v);
  }
  return c;
}

TEST(RtlTone, Mono12To8BitExactWithBackpressure) {
  using Tone = rtl::RtlTone<PixelMono12, 8, false>;
  const std::vector<cv::Mat> frames = {random_image(19, 37, CV_16UC1, 4095, 1u),
                                       random_image(19, 37, CV_16UC1, 2000, 2u)};
  const std::vector<std::uint16_t> table = curve(12, 8, 3u);
  Tone t;
  t.width = 37;
  t.height = 19;
  t.bypass = false;
  HlsToneModel h(PixelKind::kMono12, 8, false);
  for (int k = 0; k < 4096; ++k) {
    t.tbl_wr_en = true;
    t.tbl_wr_addr = k;
    t.tbl_wr_data = table[static_cast<std::size_t>(k)];
    t.tick();
  }
  t.tbl_wr_en = false;
  t.commit = true;
  t.tick();
  t.commit = false;
  h.write_table(0, table);
  h.commit();
  const std::vector<std::uint32_t> rtl = stream(t, frames, 4u);
  std::vector<std::uint32_t> hls;
  ToneStatsRegisters last;
  for (const cv::Mat& f : frames) {
    const ToneRun r = h.run_frame(f, false);
    const auto w = words_of<Tone>(r.image, 8);
    hls.insert(hls.end(), w.begin(), w.end());
    last = r.stats;
  }
  expect_equal<Tone>(rtl, hls, 37);
  expect_stats_equal(t, last);
}

TEST(RtlTone, RgbPerChannelAndSharedBitExact) {
  const cv::Mat img = random_image(16, 24, CV_8UC3, 255, 11u);
  {
    using Tone = rtl::RtlTone<PixelRgb8, 10, true>;
    Tone t;
    t.width = 24;
    t.height = 16;
    t.bypass = false;
    HlsToneModel h(PixelKind::kRgb8, 10, true);
    for (int sel = 0; sel < 3; ++sel) {
      const std::vector<std::uint16_t> table = curve(8, 10, 20u + static_cast<unsigned>(sel));
      h.write_table(sel, table);
      for (int k = 0; k < 256; ++k) {
        t.tbl_wr_en = true;
        t.tbl_wr_sel = sel;
        t.tbl_wr_addr = k;
        t.tbl_wr_data = table[static_cast<std::size_t>(k)];
        t.tick();
      }
    }
    t.tbl_wr_en = false;
    t.commit = true;
    t.tick();
    t.commit = false;
    h.commit();
    const ToneRun r = h.run_frame(img, false);
    expect_equal<Tone>(stream(t, {img}, 12u), words_of<Tone>(r.image, 10), 24);
    expect_stats_equal(t, r.stats);
  }
  {
    using Tone = rtl::RtlTone<PixelRgb8, 8, false>;
    Tone t;
    t.width = 24;
    t.height = 16;
    t.bypass = true;
    HlsToneModel h(PixelKind::kRgb8, 8, false);
    const ToneRun r = h.run_frame(img, true);
    expect_equal<Tone>(stream(t, {img}, 13u), words_of<Tone>(r.image, 8), 24);
    expect_stats_equal(t, r.stats);
  }
}

TEST(RtlTone, CommitMidFrameTakesEffectAtTheNextFrame) {
  using Tone = rtl::RtlTone<PixelMono8, 8, false>;
  const cv::Mat a = random_image(24, 32, CV_8UC1, 255, 31u),
                b = random_image(24, 32, CV_8UC1, 255, 32u);
  const std::vector<std::uint16_t> t1 = curve(8, 8, 33u), t2 = curve(8, 8, 34u);
  Tone t;
  t.width = 32;
  t.height = 24;
  t.bypass = false;
  for (int k = 0; k < 256; ++k) {
    t.tbl_wr_en = true;
    t.tbl_wr_addr = k;
    t.tbl_wr_data = t1[static_cast<std::size_t>(k)];
    t.tick();
  }
  t.tbl_wr_en = false;
  t.commit = true;
  t.tick();
  t.commit = false;
  // The second table is written and committed while frame a streams (from its 10th beat; the
  // 257 clocks of writes end well before frame a's 768 beats).
  const std::vector<std::uint32_t> rtl = stream(t, {a, b}, 35u, 10, &t2);
  HlsToneModel h(PixelKind::kMono8, 8, false);
  h.write_table(0, t1);
  h.commit();
  std::vector<std::uint32_t> hls = words_of<Tone>(h.run_frame(a, false).image, 8);
  h.write_table(0, t2);
  h.commit();
  const auto second = words_of<Tone>(h.run_frame(b, false).image, 8);
  hls.insert(hls.end(), second.begin(), second.end());
  expect_equal<Tone>(rtl, hls, 32);
  EXPECT_EQ(t.flags, 0u);
}

TEST(RtlTone, InputTapMatchesHls) {
  using Tone = rtl::RtlTone<PixelMono8, 8, false>;
  const cv::Mat corrected = random_image(12, 20, CV_8UC1, 255, 41u);
  const cv::Mat input = random_image(17, 23, CV_8UC1, 90, 42u);
  Tone t;
  t.width = 20;
  t.height = 12;
  t.tap_width = 23;
  t.tap_height = 17;
  t.stats_tap = true;
  // The core's input beats arrive on the tap port (here before the corrected frame).
  const auto in_beats = beats_of<Tone>(input);
  for (const auto& b : in_beats) {
    t.tap_valid = true;
    t.tap_tdata = b.data;
    t.tap_tuser = b.user;
    t.tick();
  }
  t.tap_valid = false;
  const std::vector<std::uint32_t> rtl = stream(t, {corrected}, 43u);
  HlsToneModel h(PixelKind::kMono8, 8, false);
  const ToneRun r = h.run_frame(corrected, true, true, input);
  expect_equal<Tone>(rtl, words_of<Tone>(r.image, 8), 20);
  expect_stats_equal(t, r.stats);
  EXPECT_EQ(t.result_pixels, 17u * 23u);
}

}  // namespace
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// The full-LUT streaming core (hls/ldc_core.h): bit-exactness vs OpenCV, line-buffer minimality,
// border and status behaviour, broken streams.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "hls/ldc_bilinear.h"
#include "hls/ldc_core.h"
#include "host/analysis/reference.h"
#include "host/hw/line_plan.h"
#include "host/hw/lut.h"
#include "host/lens/error_stats.h"
#include "host/sim/hls_model.h"

namespace ldc {
namespace {

// ----- helpers -----------------------------------------------------------------------------------

/// A textured test image: smooth gradients, sharp edges and seeded noise (so interpolation
/// matters at every position and swapped taps show).
cv::Mat test_image(int w, int h, int type, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(-12, 12);
  const int channels = CV_MAT_CN(type);
  const double maxv = CV_MAT_DEPTH(type) == CV_16U ? 4095.0 : 255.0;
  cv::Mat img(h, w, type);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      for (int c = 0; c < channels; ++c) {
        double s = 0.5 + 0.3 * std::sin(0.07 * u + 0.11 * v + c) +
                   0.15 * (((u / 7 + v / 5 + c) % 2) ? 1 : -1);
        s = s * maxv + noise(rng) * maxv / 255.0;
        const int q = static_cast<int>(std::lround(std::min(std::max(s, 0.0), maxv)));
        if (CV_MAT_DEPTH(type) == CV_16U)
          img.ptr<std::uint16_t>(v)[u * channels + c] = static_cast<std::uint16_t>(q);
        else
          img.ptr<std::uint8_t>(v)[u * channels + c] = static_cast<std::uint8_t>(q);
      }
  return img;
}

/// Brown radial map with k1 (negative: barrel source, the map pulls inwards).
DenseMap radial_map(int w, int h, double k1, double k2, double f, double shift_x = 0,
                    double zoom = 1.0) {
  DenseMap m(w, h);
  const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double x = (u - cx) / f, y = (v - cy) / f, r2 = x * x + y * y;
      const double kr = 1 + k1 * r2 + k2 * r2 * r2;
      m.x[m.index(u, v)] = cx + zoom * f * x * kr + shift_x;
      m.y[m.index(u, v)] = cy + zoom * f * y * kr;
    }
  return m;
}

std::string first_mismatches(const cv::Mat& got, const cv::Mat& want, int limit = 8) {
  std::ostringstream s;
  int n = 0;
  const int ch = got.channels();
  for (int v = 0; v < got.rows && n < limit; ++v)
    for (int u = 0; u < got.cols && n < limit; ++u)
      for (int c = 0; c < ch && n < limit; ++c) {
        const int a = got.depth() == CV_16U ? got.ptr<std::uint16_t>(v)[u * ch + c]
                                            : got.ptr<std::uint8_t>(v)[u * ch + c];
        const int b = want.depth() == CV_16U ? want.ptr<std::uint16_t>(v)[u * ch + c]
                                             : want.ptr<std::uint8_t>(v)[u * ch + c];
        if (a != b) {
          s << "  (" << u << "," << v << ") ch" << c << ": core " << a << " expected " << b << "\n";
          ++n;
        }
      }
  return s.str();
}

std::size_t count_mismatches(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a.reshape(1), b.reshape(1), diff);
  return static_cast<std::size_t>(cv::countNonZero(diff));
}

/// cv::remap with the fixed-point maps cv::convertMaps makes from the float version of `m`.
cv::Mat opencv_fixed_remap(const cv::Mat& src, const DenseMap& m, int border) {
  cv::Mat fx(m.height, m.width, CV_32FC1), fy(m.height, m.width, CV_32FC1);
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) {
      fx.at<float>(v, u) = static_cast<float>(m.x[m.index(u, v)]);
      fy.at<float>(v, u) = static_cast<float>(m.y[m.index(u, v)]);
    }
  cv::Mat map1, map2, dst;
  cv::convertMaps(fx, fy, map1, map2, CV_16SC2);
  cv::remap(src, dst, map1, map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(border));
  return dst;
}

HlsRun run_core(const cv::Mat& src, const DenseMap& m, Preset preset, int border,
                int rows_delta = 0, LinePlan* plan_out = nullptr) {
  const QuantizedLut lut = quantize_map(m, preset, src.cols, src.rows);
  const LinePlan plan = plan_line_buffer(lut, src.cols, src.rows);
  if (plan_out) *plan_out = plan;
  CoreRegisters regs;
  regs.line_rows = plan.line_rows + rows_delta;
  regs.latency_rows = plan.latency_rows;
  regs.border = static_cast<std::uint32_t>(border);
  return run_hls_model(src, pixel_kind_for_image(src), lut, regs);
}

// ----- bilinear datapath, hard-coded values
// -------------------------------------------------------

TEST(Bilinear, OpenCvPresetHandValues) {
  using B = Bilinear<PixelMono8, hw::PrecisionOpenCV>;
  // Integer position: weights (32, 0) -> exactly p00.
  EXPECT_EQ(B::sample(200, 0, 0, 0, 0, 0).to_int(), 200);
  // Half way in x between 10 and 21: (10*16 + 21*16) * 32 = 15872; (15872 + 512) >> 10 = 16.
  EXPECT_EQ(B::sample(10, 21, 10, 21, 16, 0).to_int(), 16);
  // (1/32, 31/32): v = (100*31 + 0*1)*1 + (0*31 + 255*1)*31 = 3100 + 7905 = 11005; +512 >> 10 = 11.
  EXPECT_EQ(B::sample(100, 0, 0, 255, 1, 31).to_int(), 11);
  // Tie in the output rounding rounds up: v = 512 * 1024 / 1024... p01 = 1 at ax = 16, ay = 0:
  // v = 1 * 16 * 32 = 512 -> (512 + 512) >> 10 = 1 (0.5 -> 1).
  EXPECT_EQ(B::sample(0, 1, 0, 0, 16, 0).to_int(), 1);
  // Max everywhere stays max (no overflow at the output register).
  EXPECT_EQ(B::sample(255, 255, 255, 255, 13, 29).to_int(), 255);
}

TEST(Bilinear, DefaultPresetWeightsAreExact) {
  using B = Bilinear<PixelMono12, hw::PrecisionDefault>;
  // F = B = 11: weight = fraction. 0.25 = 512/2048.
  EXPECT_EQ(B::weight(B::Frac(512)).to_int(), 512);
  // 4095 * 0.25 + 0 * 0.75 = 1023.75 -> 1024.
  EXPECT_EQ(B::sample(0, 4095, 0, 4095, 512, 0).to_int(), 1024);
  // Two-dimensional: 0.5, 0.5 of (0, 1000, 2000, 3001) = 1500.25 -> 1500.
  EXPECT_EQ(B::sample(0, 1000, 2000, 3001, 1024, 1024).to_int(), 1500);
  EXPECT_EQ(B::sample(4095, 4095, 4095, 4095, 2047, 2047).to_int(), 4095);
}

TEST(Bilinear, RgbChannelsShareWeights) {
  using B = Bilinear<PixelRgb8, hw::PrecisionOpenCV>;
  // Channel bytes (c2 c1 c0): p00 = 0x0A'14'1E, p01 = 0x14'28'3C; ax = 0.5.
  const PixelRgb8::Word out = B::pixel(0x0A141E, 0x14283C, 0x0A141E, 0x14283C, 16, 0);
  EXPECT_EQ(out.to_uint64(), 0x0F1E2Du);
}

// ----- bit-exact with OpenCV's fixed-point remap
// ---------------------------------------------------

struct OpenCvCase {
  const char* name;
  int type;
  double k1, k2, shift, zoom;
};

class CoreVsOpenCv : public ::testing::TestWithParam<OpenCvCase> {};

TEST_P(CoreVsOpenCv, EveryPixelEqual) {
  const OpenCvCase& c = GetParam();
  const int w = 200, h = 150, border = 37;
  const cv::Mat src = test_image(w, h, c.type, 1234u);
  const DenseMap m = radial_map(w, h, c.k1, c.k2, 160.0, c.shift, c.zoom);
  const cv::Mat want = opencv_fixed_remap(src, m, border);
  const HlsRun run = run_core(src, m, Preset::kOpenCV, border);
  EXPECT_EQ(run.status.flags & ~(hw::kStatusOutside | hw::kStatusPartialBorder), 0u)
      << status_flag_names(run.status.flags);
  const std::size_t bad = count_mismatches(run.image, want);
  EXPECT_EQ(bad, 0u) << c.name << ": " << bad << " differing samples; first:\n"
                     << first_mismatches(run.image, want);
  // The case must exercise the border: some pixels fully and some partly outside.
  EXPECT_GT(run.status.partial_pixels, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Maps, CoreVsOpenCv,
    // zoom > 1 with barrel keeps the whole source in view (alpha = 1 style): borders appear.
    ::testing::Values(OpenCvCase{"mono barrel", CV_8UC1, -0.35, 0.08, 0.0, 1.45},
                      OpenCvCase{"mono pincushion", CV_8UC1, 0.25, 0.05, 0.0, 1.0},
                      OpenCvCase{"rgb barrel", CV_8UC3, -0.35, 0.08, 0.0, 1.45},
                      OpenCvCase{"rgb pincushion", CV_8UC3, 0.25, 0.05, 0.0, 1.0},
                      OpenCvCase{"mono shifted out", CV_8UC1, -0.1, 0.0, 60.3, 1.0}),
    [](const ::testing::TestParamInfo<OpenCvCase>& i) {
      std::string s = i.param.name;
      for (char& ch : s)
        if (ch == ' ') ch = '_';
      return s;
    });

TEST(CoreVsOpenCv, TiesAtOneSixtyFourthRoundToEven) {
  // Coordinates k + 1/64 are exact ties of cvRound(x * 32); OpenCV rounds them to even.
  const int w = 64, h = 48;
  const cv::Mat src = test_image(w, h, CV_8UC1, 99u);
  DenseMap m(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      m.x[m.index(u, v)] = u * 0.5 + (u % 4) / 64.0 + 3.0 / 64.0;
      m.y[m.index(u, v)] = v * 0.75 + (v % 3) / 64.0 + 1.0 / 64.0;
    }
  const cv::Mat want = opencv_fixed_remap(src, m, 0);
  const HlsRun run = run_core(src, m, Preset::kOpenCV, 0);
  EXPECT_EQ(count_mismatches(run.image, want), 0u) << first_mismatches(run.image, want);
}

// ----- default preset: correct rounding of the exact bilinear value
// --------------------------------

TEST(CoreDefaultPreset, MatchesIndependentIntegerBilinear) {
  // Oracle written differently from the core: 2D weight products, one division at the end.
  const int w = 160, h = 120, border = 5;
  const cv::Mat src = test_image(w, h, CV_16UC1, 7u);
  const DenseMap m = radial_map(w, h, -0.3, 0.1, 130.0);
  const QuantizedLut lut = quantize_map(m, Preset::kDefault, w, h);
  const HlsRun run = run_core(src, m, Preset::kDefault, border);
  const int f = lut.format.frac_bits;
  const std::int64_t one = std::int64_t{1} << f;
  std::size_t bad = 0;
  std::ostringstream first;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = m.index(u, v);
      std::int64_t want = border;
      if (lut.x[i] != lut.format.outside_raw) {
        const std::int64_t x0 = lut.x[i] >> f, y0 = lut.y[i] >> f;  // arithmetic shift = floor
        const std::int64_t ax = lut.x[i] & (one - 1), ay = lut.y[i] & (one - 1);
        auto tap = [&](std::int64_t x, std::int64_t y) -> std::int64_t {
          return (x < 0 || y < 0 || x >= w || y >= h)
                     ? border
                     : src.at<std::uint16_t>(static_cast<int>(y), static_cast<int>(x));
        };
        const std::int64_t acc = (one - ax) * (one - ay) * tap(x0, y0) +
                                 ax * (one - ay) * tap(x0 + 1, y0) +
                                 (one - ax) * ay * tap(x0, y0 + 1) + ax * ay * tap(x0 + 1, y0 + 1);
        want = (acc + (one * one) / 2) / (one * one);
      }
      const int got = run.image.at<std::uint16_t>(v, u);
      if (got != want && bad++ < 8)
        first << "  (" << u << "," << v << "): core " << got << " expected " << want << "\n";
    }
  EXPECT_EQ(bad, 0u) << first.str();
}

TEST(CoreDefaultPreset, BeatsOpenCvAgainstF64Reference) {
  const int w = 320, h = 240;
  cv::Mat src = test_image(w, h, CV_8UC1, 2024u);
  cv::GaussianBlur(src, src, cv::Size(0, 0), 1.2);  // natural-image-like spectrum
  const DenseMap m = radial_map(w, h, -0.3, 0.1, 260.0);
  const cv::Mat ref = reference_remap(src, m, 0.0);
  const PixelErrorStats ours =
      pixel_error_stats(run_core(src, m, Preset::kDefault, 0).image, ref, 255);
  const PixelErrorStats cv = pixel_error_stats(opencv_fixed_remap(src, m, 0), ref, 255);
  std::printf("default: max %.3f mean %.4f off %.3f%% | opencv: max %.3f mean %.4f off %.3f%%\n",
              ours.max_abs, ours.mean_abs, 100 * ours.frac_not_correctly_rounded, cv.max_abs,
              cv.mean_abs, 100 * cv.frac_not_correctly_rounded);
  EXPECT_LT(ours.max_abs, cv.max_abs);
  EXPECT_LT(ours.mean_abs, cv.mean_abs);
  EXPECT_LT(ours.frac_not_correctly_rounded, cv.frac_not_correctly_rounded);
  EXPECT_LE(ours.max_abs, 0.75);
  EXPECT_LE(ours.frac_not_correctly_rounded, 0.01);
}

// ----- line buffer: N is minimal
// --------------------------------------------------------------------

TEST(CoreLineBuffer, PlannedRowsAreMinimal) {
  // Strong barrel correction plus a vertical shear: rows far apart within one output row.
  const int w = 160, h = 120;
  const cv::Mat src = test_image(w, h, CV_8UC1, 5u);
  DenseMap m = radial_map(w, h, -0.45, 0.12, 110.0);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) m.y[m.index(u, v)] += 0.08 * (u - w / 2);
  LinePlan plan;
  const HlsRun ok = run_core(src, m, Preset::kOpenCV, 0, 0, &plan);
  ASSERT_GT(plan.line_rows, 20) << "the map should need many rows";
  ASSERT_LE(plan.line_rows, hw::kMaxLineRows);
  EXPECT_EQ(ok.status.flags & hw::kStatusScheduleViolation, 0u);
  EXPECT_EQ(ok.status.schedule_violations, 0u);
  const cv::Mat want = opencv_fixed_remap(src, m, 0);
  EXPECT_EQ(count_mismatches(ok.image, want), 0u) << first_mismatches(ok.image, want);

  const HlsRun tight = run_core(src, m, Preset::kOpenCV, 0, -1);
  EXPECT_NE(tight.status.flags & hw::kStatusScheduleViolation, 0u);
  EXPECT_GT(tight.status.schedule_violations, 0u);
}

TEST(CoreLineBuffer, LatencyOneLessViolates) {
  const int w = 96, h = 64;
  const cv::Mat src = test_image(w, h, CV_8UC1, 8u);
  const DenseMap m = radial_map(w, h, -0.3, 0.05, 70.0);
  const QuantizedLut lut = quantize_map(m, Preset::kOpenCV, w, h);
  const LinePlan plan = plan_line_buffer(lut, w, h);
  ASSERT_GT(plan.latency_rows, 0);
  CoreRegisters regs{plan.line_rows + 4, plan.latency_rows - 1, 0};
  const HlsRun run = run_hls_model(src, PixelKind::kMono8, lut, regs);
  EXPECT_NE(run.status.flags & hw::kStatusScheduleViolation, 0u);
}

TEST(CoreLineBuffer, IdentityNeedsTwoRowsAndOneRowLatency) {
  const int w = 32, h = 16;
  DenseMap m(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      m.x[m.index(u, v)] = u;
      m.y[m.index(u, v)] = v;
    }
  const QuantizedLut lut = quantize_map(m, Preset::kDefault, w, h);
  const LinePlan plan = plan_line_buffer(lut, w, h);
  // Output row v reads rows v (weight 1) and v+1 (weight 0, still fetched): L = 2, N = 3.
  EXPECT_EQ(plan.latency_rows, 2);
  EXPECT_EQ(plan.line_rows, 3);
  const cv::Mat src = test_image(w, h, CV_8UC1, 3u);
  const HlsRun run = run_hls_model(src, PixelKind::kMono8, lut, {3, 2, 0});
  EXPECT_EQ(count_mismatches(run.image, src), 0u) << first_mismatches(run.image, src);
  EXPECT_EQ(run.status.flags & hw::kStatusScheduleViolation, 0u);
}

// ----- the two C-simulation drivers execute the same clocks
// ---------------------------------------

TEST(CoreDrivers, RowByRowEqualsWholeFrameRunFrame) {
  const int w = 120, h = 90;
  for (const int type : {CV_8UC1, CV_8UC3, CV_16UC1}) {
    const cv::Mat src = test_image(w, h, type, 11u);
    const DenseMap m = radial_map(w, h, -0.4, 0.1, 90.0, 0.0, 1.3);
    for (const Preset p : {Preset::kDefault, Preset::kOpenCV})
      for (const int delta : {0, -2}) {  // -2: with schedule violations
        const QuantizedLut lut = quantize_map(m, p, w, h);
        const LinePlan plan = plan_line_buffer(lut, w, h);
        const CoreRegisters regs{plan.line_rows + delta, plan.latency_rows, 9};
        const HlsRun a =
            run_hls_model(src, pixel_kind_for_image(src), lut, regs, HlsDriver::kRowByRow);
        const HlsRun b =
            run_hls_model(src, pixel_kind_for_image(src), lut, regs, HlsDriver::kWholeFrame);
        EXPECT_EQ(count_mismatches(a.image, b.image), 0u) << first_mismatches(a.image, b.image);
        EXPECT_EQ(a.status.flags, b.status.flags);
        EXPECT_EQ(a.status.schedule_violations, b.status.schedule_violations);
        EXPECT_EQ(a.status.cycles, b.status.cycles);
        EXPECT_EQ(a.status.cycles, static_cast<std::uint64_t>(plan.cycles_per_frame()));
      }
  }
}

// ----- border and config status
// -------------------------------------------------------------------

TEST(CoreStatus, WhollyOutsideGivesBorderAndCounts) {
  const int w = 40, h = 30;
  const cv::Mat src = test_image(w, h, CV_8UC1, 4u);
  DenseMap m(w, h);
  for (std::size_t i = 0; i < m.x.size(); ++i) {
    m.x[i] = -5.0;
    m.y[i] = 3.0;
  }
  const HlsRun run = run_core(src, m, Preset::kDefault, 201);
  EXPECT_EQ(run.status.outside_pixels, static_cast<std::uint64_t>(w * h));
  EXPECT_NE(run.status.flags & hw::kStatusOutside, 0u);
  EXPECT_EQ(cv::countNonZero(run.image != 201), 0);
}

// The one-adder counter update the core uses where a beat can carry two stream errors.
TEST(CoreStatus, SaturatingAddClampsAtMax) {
  ap_uint<4> c = 0b1100;
  saturating_add(c, ap_uint<2>(2));
  EXPECT_EQ(c.to_uint(), 0b1110u);  // max - 1
  saturating_add(c, ap_uint<2>(1));
  EXPECT_EQ(c.to_uint(), 0b1111u);  // max
  saturating_add(c, ap_uint<2>(2));
  EXPECT_EQ(c.to_uint(), 0b1111u);  // stays at max, no wrap
  ap_uint<4> d = 0b1110;
  saturating_add(d, ap_uint<2>(3));
  EXPECT_EQ(d.to_uint(), 0b1111u);  // max - 1 + 3 clamps
  saturating_add(d, ap_uint<2>(0));
  EXPECT_EQ(d.to_uint(), 0b1111u);
  ap_uint<4> z = 0;
  saturating_add(z, ap_uint<2>(0));
  EXPECT_EQ(z.to_uint(), 0u);
}

TEST(CoreStatus, CapacityExceededIsConfigError) {
  const int w = 40, h = 30;
  const cv::Mat src = test_image(w, h, CV_8UC1, 4u);
  const DenseMap m = radial_map(w, h, 0, 0, 30);
  const QuantizedLut lut = quantize_map(m, Preset::kDefault, w, h);
  const HlsRun run = run_hls_model(src, PixelKind::kMono8, lut, {hw::kMaxLineRows + 1, 2, 0});
  EXPECT_EQ(run.status.flags, static_cast<std::uint32_t>(hw::kStatusConfigError));
  EXPECT_EQ(run.status.in_pixels, 0u);
}

// ----- broken input streams ----------------------------------------------------------------------

using Core8 = LutCore<PixelMono8, hw::PrecisionDefault, 64, 64, 16>;

struct StreamRun {
  CoreStatus status;
  std::size_t out_beats;
};

/// Feeds a w x h identity frame whose beats pass through `edit` (index, beat&) -> keep?
template <class Edit>
StreamRun run_edited_stream(int w, int h, Edit edit) {
  hls::stream<Core8::Beat> in, out;
  hls::stream<Core8::LutWord> lut;
  int k = 0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u, ++k) {
      Core8::Beat b;
      b.data = static_cast<unsigned>((u + v) & 255);
      b.keep = -1;
      b.strb = -1;
      b.user = (k == 0) ? 1 : 0;
      b.last = (u == w - 1) ? 1 : 0;
      b.id = 0;
      b.dest = 0;
      if (edit(k, b)) in.write(b);
    }
  using Fmt = hw::LutFormat<hw::PrecisionDefault>;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::uint64_t x = static_cast<std::uint64_t>(u) << Fmt::kFracBits;
      const std::uint64_t y = static_cast<std::uint64_t>(v) << Fmt::kFracBits;
      lut.write(Core8::LutWord(x | (y << Fmt::kCoordBits)));
    }
  CoreConfig<PixelMono8> cfg;
  cfg.in_width = w;
  cfg.in_height = h;
  cfg.out_width = w;
  cfg.out_height = h;
  cfg.line_rows = 3;
  cfg.latency_rows = 2;
  cfg.border = 0;
  StreamRun r;
  Core8::run_frame(in, lut, out, cfg, r.status);
  r.out_beats = out.size();
  return r;
}

TEST(CoreStream, WellFormedFrameHasNoStreamErrors) {
  const StreamRun r = run_edited_stream(16, 8, [](int, Core8::Beat&) { return true; });
  EXPECT_EQ(r.status.flags.to_uint64() & ~std::uint64_t{hw::kStatusPartialBorder}, 0u);
  EXPECT_EQ(r.out_beats, 128u);
}

TEST(CoreStream, MissingSofIsFlagged) {
  const StreamRun r = run_edited_stream(16, 8, [](int k, Core8::Beat& b) {
    if (k == 0) b.user = 0;
    return true;
  });
  EXPECT_NE(r.status.flags.to_uint64() & hw::kStatusSofMissing, 0u);
  EXPECT_EQ(r.out_beats, 128u);
}

TEST(CoreStream, SofMidFrameIsFlagged) {
  const StreamRun r = run_edited_stream(16, 8, [](int k, Core8::Beat& b) {
    if (k == 40) b.user = 1;
    return true;
  });
  EXPECT_NE(r.status.flags.to_uint64() & hw::kStatusSofUnexpected, 0u);
}

TEST(CoreStream, EarlyTlastPadsTheLineAndFlags) {
  // Line 2 ends after 10 of 16 pixels: the core pads it and stays aligned for later lines.
  const StreamRun r = run_edited_stream(16, 8, [](int k, Core8::Beat& b) {
    const int u = k % 16, v = k / 16;
    if (v == 2 && u == 9) b.last = 1;
    return !(v == 2 && u > 9);
  });
  EXPECT_NE(r.status.flags.to_uint64() & hw::kStatusEolEarly, 0u);
  EXPECT_EQ(r.status.flags.to_uint64() & hw::kStatusEolMissing, 0u);
  EXPECT_EQ(r.status.in_pixels.to_uint64(), 128u - 6u);
  EXPECT_EQ(r.out_beats, 128u);
}

TEST(CoreStream, TwoErrorsOnOneBeatCountTwice) {
  // The first beat has no SOF and an early TLAST: two stream errors on one clock, counted by one
  // saturating add; line 0 is padded after it.
  const StreamRun r = run_edited_stream(16, 8, [](int k, Core8::Beat& b) {
    if (k == 0) {
      b.user = 0;
      b.last = 1;
    }
    return k == 0 || k >= 16;
  });
  EXPECT_NE(r.status.flags.to_uint64() & hw::kStatusSofMissing, 0u);
  EXPECT_NE(r.status.flags.to_uint64() & hw::kStatusEolEarly, 0u);
  EXPECT_EQ(r.status.stream_errors.to_uint64(), 2u);
  EXPECT_EQ(r.status.in_pixels.to_uint64(), 128u - 15u);
  EXPECT_EQ(r.out_beats, 128u);
}

TEST(CoreStream, MissingTlastIsFlagged) {
  const StreamRun r = run_edited_stream(16, 8, [](int k, Core8::Beat& b) {
    if (k == 16 * 3 + 15) b.last = 0;
    return true;
  });
  EXPECT_NE(r.status.flags.to_uint64() & hw::kStatusEolMissing, 0u);
}

}  // namespace
}  // namespace ldc

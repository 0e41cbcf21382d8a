// SPDX-License-Identifier: Apache-2.0
// Precision regression (host/sweep, precision_core): the default format of every mode stays within
// its recorded error bounds (the failure says by how much), a small sweep is monotone and picks the
// cheapest format, the swept datapath is the very core the presets run, uncompiled generator
// formats are refused clearly, and pixel-datapath formats (the fast engine's runtime F, B) are not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "host/flows/generate.h"
#include "host/flows/sweep.h"
#include "host/flows/vectors.h"
#include "host/sim/hls_model.h"
#include "host/sim/precision_core.h"
#include "host/util/error.h"
#include "host/util/file_util.h"
#include "host/util/parallel.h"

namespace ldc {
namespace {
namespace fs = std::filesystem;

/// A 320x240 camera with radial and tangential distortion (a small real-lens stand-in).
LensModel regression_lens() {
  LensModel l;
  l.kind = LensKind::kBrown;
  l.image_width = 320;
  l.image_height = 240;
  l.camera = CameraMatrix{250, 250, 161.3, 118.2};
  l.brown = {-0.28, 0.07, 0.001, -0.0008, 0, 0, 0, 0};
  return l;
}

/// Recorded errors of the default formats on regression_lens(): the measured values when the
/// bound was last set, rounded up by about 20 %. Oracle: regression only (the implementation's
/// own figures); DefaultFormatsWithinDerivedBounds checks the same figures against derived bounds.
/// Tighten them when an improvement lands; a change that makes a default format worse fails here.
struct Recorded {
  CoordMode mode;
  double coord_max_px;     ///< quantized generator vs exact map
  double pixel_max;        ///< bit-accurate datapath vs the f64 reference, grey levels
  double pct_not_rounded;  ///< % of pixels not equal to the correctly rounded f64 value
};
constexpr Recorded kRecorded[] = {
    {CoordMode::kLut, 0.00042, 0.62, 0.40},     // measured 0.000345 px, 0.520, 0.327 %
    {CoordMode::kPoly, 0.00050, 0.62, 0.40},    // measured 0.000412 px, 0.519, 0.323 %
    {CoordMode::kRadial, 0.00050, 0.62, 0.40},  // measured 0.000418 px, 0.517, 0.318 %
    {CoordMode::kMesh, 0.088, 7.9, 39.0},       // measured 0.0730 px, 6.54, 32.1 % (16 px mesh)
};

SweepRequest request(CoordMode mode) {
  SweepRequest rq;
  rq.generate.lens_model = regression_lens();
  rq.generate.mode = mode;
  return rq;
}

/// Largest step between horizontally (dx) or vertically adjacent taps of `img` extended by the
/// border value `border` one pixel beyond each edge (the taps the core and the reference read).
int max_step(const cv::Mat& img, int border, bool dx) {
  auto tap = [&](int x, int y) {
    return (x < 0 || y < 0 || x >= img.cols || y >= img.rows) ? border
                                                              : int{img.at<std::uint8_t>(y, x)};
  };
  int g = 0;
  for (int y = -1; y <= img.rows - (dx ? 0 : 1); ++y)
    for (int x = -1; x <= img.cols - (dx ? 1 : 0); ++x)
      g = std::max(g, std::abs(tap(x + (dx ? 1 : 0), y + (dx ? 0 : 1)) - tap(x, y)));
  return g;
}

std::string excess(const std::string& what, double got, double bound, const std::string& unit) {
  std::ostringstream s;
  s << what << " " << got << unit << " exceeds the recorded bound " << bound << unit << " by "
    << got - bound << unit << " (" << 100.0 * (got - bound) / bound << " %)";
  return s.str();
}

// Each default format within its recorded bound (regression only) and, beside it, within bounds
// not taken from the implementation (derived, docs/oracles.md):
//  - full LUT: rounding each axis to F = 11 bits, the coordinate error is at most sqrt(2) 2^-12 px;
//  - generators: within their contract, the default --max-coord-error (0.125 px);
//  - pixels: |out - f64| <= e (Gx + Gy) + 1/2, e the measured coordinate error (the Euclidean
//    maximum, >= each axis), Gx, Gy the largest adjacent steps of the sweep's test image with its
//    border (B = F: the weights add no rounding).
TEST(PrecisionRegression, DefaultFormatsStayWithinRecordedAndDerivedBounds) {
  const MapSource ms = prepare_map_source(request(CoordMode::kLut).generate);
  const SweepRequest probe = request(CoordMode::kLut);
  const cv::Mat img = vector_test_image(ms.src_width, ms.src_height, CV_8UC1, 8, probe.image_seed);
  const int border = static_cast<int>(probe.generate.border);
  const int gx = max_step(img, border, true), gy = max_step(img, border, false);
  std::printf("sweep image %dx%d: Gx %d, Gy %d grey levels per px\n", img.cols, img.rows, gx, gy);
  // The four modes are independent configurations: they run in parallel (one thread each).
  constexpr std::size_t kModes = sizeof kRecorded / sizeof kRecorded[0];
  std::vector<SweepResult> results(kModes);
  for_each_job(kModes, 0, [&](std::size_t k) {
    SweepRequest rq = request(kRecorded[k].mode);
    rq.threads = 1;
    results[k] = run_sweep(rq);
  });
  for (std::size_t k = 0; k < kModes; ++k) {
    const Recorded& r = kRecorded[k];
    const SweepResult& res = results[k];
    ASSERT_EQ(res.points.size(), 1u);
    const SweepPoint& p = res.points[0];
    ASSERT_TRUE(p.ran) << p.failure;
    const std::string mode = coord_mode_name(r.mode) + " default format: ";
    std::printf("%-8s coord max %.6f px, pixel max %.4f, %.3f %% not correctly rounded\n",
                coord_mode_name(r.mode).c_str(), p.coord.stats.max, p.pixel.max_abs,
                100.0 * p.pixel.frac_not_correctly_rounded);
    EXPECT_LE(p.coord.stats.max, r.coord_max_px)
        << excess(mode + "max coordinate error", p.coord.stats.max, r.coord_max_px, " px");
    EXPECT_LE(p.pixel.max_abs, r.pixel_max)
        << excess(mode + "max pixel error", p.pixel.max_abs, r.pixel_max, " grey levels");
    EXPECT_LE(100.0 * p.pixel.frac_not_correctly_rounded, r.pct_not_rounded)
        << excess(mode + "share of pixels not correctly rounded",
                  100.0 * p.pixel.frac_not_correctly_rounded, r.pct_not_rounded, " %");
    const double coord_bound =
        r.mode == CoordMode::kLut ? std::sqrt(2.0) * std::ldexp(1.0, -12) : kDefaultMaxCoordError;
    const double pixel_bound = p.coord.stats.max * (gx + gy) + 0.5;
    std::printf("         derived bounds: coord %.6f px, pixel %.4f\n", coord_bound, pixel_bound);
    EXPECT_LE(p.coord.stats.max, coord_bound) << mode << "derived coordinate bound";
    EXPECT_LE(p.pixel.max_abs, pixel_bound) << mode << "derived pixel bound";
  }
}

TEST(PrecisionRegression, SmallSweepIsMonotoneAndPicksTheCheapest) {
  SweepRequest rq = request(CoordMode::kLut);
  rq.coord_frac = BitRange{7, 11};
  rq.max_coord_error = 1.0 / 512;
  std::size_t calls = 0;
  rq.progress = [&](std::size_t done, std::size_t total, const SweepPoint&) {
    ++calls;
    EXPECT_EQ(total, 5u);
    EXPECT_EQ(done, calls);
  };
  const SweepResult r = run_sweep(rq);
  ASSERT_EQ(r.points.size(), 5u);
  EXPECT_EQ(r.swept, "coord_frac");
  for (std::size_t k = 1; k < r.points.size(); ++k)
    EXPECT_LT(r.points[k].coord.stats.max, r.points[k - 1].coord.stats.max);
  // Rounding to F bits: max error sqrt(2) 2^-(F+1); 1/512 needs F = 9 (0.00138), F = 8 misses.
  ASSERT_GE(r.cheapest, 0);
  EXPECT_EQ(r.points[static_cast<std::size_t>(r.cheapest)].format.coord_frac_bits, 9);
  EXPECT_NE(
      r.verdict.find("cheapest format meeting max coordinate error <= 0.00195312 px: F=9 B=9"),
      std::string::npos)
      << r.verdict;
  const fs::path dir = fs::path(LDC_BINARY_DIR) / "test_precision_regression";
  fs::remove_all(dir);
  write_sweep(r, dir.string());
  const std::string csv = read_file_text((dir / "sweep.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_EQ(csv.substr(0, 40), "mode,coord_frac_bits,weight_bits,coef_fr");
  const nlohmann::json j = nlohmann::json::parse(read_file_text((dir / "sweep.json").string()));
  EXPECT_EQ(j.at("cheapest"), r.cheapest);
  EXPECT_GT(fs::file_size(dir / "sweep.png"), 1000u);
}

TEST(PrecisionRegression, ImpossibleBoundIsStatedClearly) {
  SweepRequest rq = request(CoordMode::kMesh);
  rq.coef_bits = BitRange{4, 6};
  rq.max_coord_error = 1e-4;
  const SweepResult r = run_sweep(rq);
  EXPECT_EQ(r.cheapest, -1);
  EXPECT_NE(r.verdict.find("no format in the swept range meets max coordinate error <= 0.0001 px"),
            std::string::npos)
      << r.verdict;
}

TEST(PrecisionRegression, SweptDatapathIsThePresetCore) {
  const GenerateRequest g = request(CoordMode::kLut).generate;
  const MapSource ms = prepare_map_source(g);
  const cv::Mat src = vector_test_image(ms.src_width, ms.src_height, CV_8UC1, 8, 5);
  const QuantizedLut a = quantize_map(ms.exact, Preset::kDefault, ms.src_width, ms.src_height);
  const QuantizedLut b = quantize_map_bits(ms.exact, 11, 11, ms.src_width, ms.src_height);
  ASSERT_EQ(a.x, b.x);
  ASSERT_EQ(a.y, b.y);
  const LinePlan plan = plan_line_buffer(a, ms.src_width, ms.src_height);
  const CoreRegisters regs{plan.line_rows, plan.latency_rows, 0};
  const HlsRun preset = run_hls_model(src, PixelKind::kMono8, a, regs);
  const HlsRun swept = run_precision_core(src, b, regs);
  EXPECT_EQ(cv::countNonZero(preset.image != swept.image), 0);
  // The OpenCV preset's word lengths (F = B = 5) through the swept table.
  const QuantizedLut c = quantize_map(ms.exact, Preset::kOpenCV, ms.src_width, ms.src_height);
  const LinePlan pc = plan_line_buffer(c, ms.src_width, ms.src_height);
  const CoreRegisters rc{pc.line_rows, pc.latency_rows, 0};
  EXPECT_EQ(cv::countNonZero(run_hls_model(src, PixelKind::kMono8, c, rc).image !=
                             run_precision_core(src, c, rc).image),
            0);
}

TEST(PrecisionRegression, EveryGeneratorFormatIsSweptInTwoDimensions) {
  // F = 8..12 x mesh offset fraction 3..8: 30 formats, of which only F = 11 and the default
  // fraction 6 are in the HLS dispatch tables; all run (fast generators and fast engine). Two
  // threads and one give the same points (oracle: the single-threaded run).
  SweepRequest rq = request(CoordMode::kMesh);
  rq.coord_frac = BitRange{8, 12};
  rq.coef_bits = BitRange{3, 8};
  rq.threads = 2;
  std::vector<std::size_t> order;
  rq.progress = [&order](std::size_t done, std::size_t, const SweepPoint&) {
    order.push_back(done);
  };
  const SweepResult two = run_sweep(rq);
  ASSERT_EQ(two.points.size(), 30u);
  EXPECT_EQ(two.swept, "formats");
  int uncompiled = 0;
  for (std::size_t k = 0; k < two.points.size(); ++k) {
    const SweepPoint& p = two.points[k];
    EXPECT_TRUE(p.ran) << k << ": " << p.failure;
    EXPECT_GT(p.pixel.samples, 0u) << k;
    EXPECT_EQ(order[k], k + 1) << "progress out of grid order";
    uncompiled += generator_compiled(CoordMode::kMesh, p.format) ? 0 : 1;
  }
  EXPECT_EQ(uncompiled, 20);
  rq.threads = 1;
  rq.progress = nullptr;
  const SweepResult one = run_sweep(rq);
  EXPECT_EQ(sweep_csv(one), sweep_csv(two));
  // Poly: F = 9 with 12 coefficient bits (not compiled) runs too; a coefficient wider than its
  // 32-bit register is refused, naming the allowed range.
  rq = request(CoordMode::kPoly);
  rq.coord_frac = BitRange{9, 9};
  rq.coef_bits = BitRange{12, 12};
  const SweepResult poly = run_sweep(rq);
  ASSERT_EQ(poly.points.size(), 1u);
  EXPECT_TRUE(poly.points[0].ran) << poly.points[0].failure;
  rq.coef_bits = BitRange{29, 29};
  try {
    run_sweep(rq);
    ADD_FAILURE() << "expected ldc::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kUsage);
    EXPECT_NE(std::string(e.what()).find("0..28"), std::string::npos) << e.what();
  }
  // The pixel datapath's (F, B) are runtime values too: F = 9, B = 6 is swept.
  rq = request(CoordMode::kLut);
  rq.coord_frac = BitRange{9, 9};
  rq.weight_bits = BitRange{6, 6};
  const auto swept = run_sweep(rq);
  ASSERT_EQ(swept.points.size(), 1u);
  EXPECT_EQ(swept.points[0].format.weight_bits, 6);
  EXPECT_GT(swept.points[0].pixel.samples, 0u);
}

}  // namespace
}  // namespace ldc

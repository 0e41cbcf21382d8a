// SPDX-License-Identifier: Apache-2.0
// Co-simulation of the Verilated ldc_core_top (rtl/) against the cycle model (rtl_model/):
// every output port compared at every clock (LockstepCore), every status, counter and evidence
// register read back and compared after every output frame, on the golden vectors of the
// Verilated formats, seeded random configurations, broken streams and random output
// backpressure. Oracle: the cycle model (itself checked against the HLS model and the golden
// vectors in rtl_model/test_golden_vectors.cpp); the vectors' expected.hex is also compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

#include "Vldc_mono10_default.h"
#include "Vldc_mono12_default.h"
#include "Vldc_mono12_default_mesh.h"
#include "Vldc_mono12_opencv.h"
#include "Vldc_mono8_default.h"
#include "Vldc_mono8_default_hd236.h"
#include "Vldc_mono8_default_hd64.h"
#include "Vldc_mono8_default_mesh.h"
#include "Vldc_mono8_default_poly.h"
#include "Vldc_mono8_default_radial.h"
#include "Vldc_mono8_opencv.h"
#include "Vldc_mono8_opencv_mesh.h"
#include "Vldc_mono8_opencv_poly.h"
#include "Vldc_mono8_opencv_radial.h"
#include "Vldc_rgb8_default.h"
#include "Vldc_rgb8_default_radial.h"
#include "Vldc_rgb8_opencv.h"
#include "host/artifacts/core_file.h"
#include "host/flows/vectors.h"
#include "host/hw/lut.h"
#include "host/sim/hls_model.h"
#include "host/util/file_util.h"
#include "host/util/image_io.h"
#include "rtl/cosim/cosim_run.h"
#include "rtl_model/rtl_runner.h"
#include "testbench/rtl_model/commit_timing_case.h"
#include "testbench/rtl_model/gen_switch_case.h"

namespace ldc {
namespace {
namespace fs = std::filesystem;
using hw::PrecisionDefault;
using hw::PrecisionOpenCV;
using rtl::CosimOutcome;
using rtl::CosimStimulus;

using Mono8 = rtl::LockstepCore<Vldc_mono8_default, PixelMono8, PrecisionDefault>;
using Mono8Cv = rtl::LockstepCore<Vldc_mono8_opencv, PixelMono8, PrecisionOpenCV>;
// The hd64_mono8_default capacity of scripts/synth (MAX_WIDTH 1920, MAX_ROWS 64).
using Mono8Hd64 = rtl::LockstepCore<Vldc_mono8_default_hd64, PixelMono8, PrecisionDefault,
                                    rtl::CoordSource::kLutStream, 1920, 64>;
// And of hd236_mono8_default (MAX_ROWS 236: 118 slots, a 7-bit slot index).
using Mono8Hd236 = rtl::LockstepCore<Vldc_mono8_default_hd236, PixelMono8, PrecisionDefault,
                                     rtl::CoordSource::kLutStream, 1920, 236>;
using Rgb8 = rtl::LockstepCore<Vldc_rgb8_default, PixelRgb8, PrecisionDefault>;
using Rgb8Cv = rtl::LockstepCore<Vldc_rgb8_opencv, PixelRgb8, PrecisionOpenCV>;
using Mono10 = rtl::LockstepCore<Vldc_mono10_default, PixelMono10, PrecisionDefault>;
using Mono12 = rtl::LockstepCore<Vldc_mono12_default, PixelMono12, PrecisionDefault>;
using Mono12Cv = rtl::LockstepCore<Vldc_mono12_opencv, PixelMono12, PrecisionOpenCV>;
using Mono8Poly = rtl::LockstepCore<Vldc_mono8_default_poly, PixelMono8, PrecisionDefault,
                                    rtl::CoordSource::kPoly>;
using Mono8CvPoly =
    rtl::LockstepCore<Vldc_mono8_opencv_poly, PixelMono8, PrecisionOpenCV, rtl::CoordSource::kPoly>;
using Mono8Mesh = rtl::LockstepCore<Vldc_mono8_default_mesh, PixelMono8, PrecisionDefault,
                                    rtl::CoordSource::kMesh>;
using Mono8CvMesh =
    rtl::LockstepCore<Vldc_mono8_opencv_mesh, PixelMono8, PrecisionOpenCV, rtl::CoordSource::kMesh>;
using Mono12Mesh = rtl::LockstepCore<Vldc_mono12_default_mesh, PixelMono12, PrecisionDefault,
                                     rtl::CoordSource::kMesh>;
using Mono8Radial = rtl::LockstepCore<Vldc_mono8_default_radial, PixelMono8, PrecisionDefault,
                                      rtl::CoordSource::kRadial>;
using Rgb8Radial = rtl::LockstepCore<Vldc_rgb8_default_radial, PixelRgb8, PrecisionDefault,
                                     rtl::CoordSource::kRadial>;
using Mono8CvRadial = rtl::LockstepCore<Vldc_mono8_opencv_radial, PixelMono8, PrecisionOpenCV,
                                        rtl::CoordSource::kRadial>;
using Frame = CosimStimulus<Mono8>::Frame;
using Tdata = Mono8::Tdata;

const fs::path kVectors = fs::path(LDC_SOURCE_DIR) / "vectors";

/// Image -> TDATA beats (UG934: RGB as channel 0 = G, 1 = B, 2 = R; OpenCV stores BGR).
template <class Core>
std::vector<typename Core::Tdata> to_tdata(const cv::Mat& img) {
  using Px = typename Core::Pixel;
  constexpr int kFromBgr[3] = {1, 0, 2};
  std::vector<typename Core::Tdata> px;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      std::uint32_t d = 0;
      for (int c = 0; c < Px::kChannels; ++c) {
        const std::uint32_t s = Px::kChannels == 3      ? img.at<cv::Vec3b>(v, u)[kFromBgr[c]]
                                : img.depth() == CV_16U ? std::uint32_t{img.at<std::uint16_t>(v, u)}
                                                        : std::uint32_t{img.at<std::uint8_t>(v, u)};
        d |= s << (c * Px::kPadBits);
      }
      px.push_back(static_cast<typename Core::Tdata>(d));
    }
  return px;
}

template <class Core>
typename CosimStimulus<Core>::Frame frame_of(const std::vector<typename Core::Tdata>& px, int w,
                                             int h) {
  typename CosimStimulus<Core>::Frame f;
  f.width = w;
  f.height = h;
  f.pixels = px;
  return f;
}

// The outcome must be a clean, complete lockstep run; prints the first mismatching clock.
template <class Core>
void expect_lockstep(const CosimOutcome<Core>& r, const std::string& what) {
  EXPECT_FALSE(r.mismatch) << what << ": first mismatch at " << r.what;
  EXPECT_TRUE(r.finished) << what << ": did not finish within the clock bound";
  EXPECT_GT(r.register_reads, 0u) << what;
}

struct VectorCase {
  std::string name;
  LoadedCore core;
  cv::Mat input, expected;
};

std::vector<std::string> vector_cases() {
  std::vector<std::string> names;
  const auto m = nlohmann::json::parse(read_file_text((kVectors / "manifest.json").string()));
  for (const auto& n : m.at("cases")) names.push_back(n.get<std::string>());
  return names;
}

template <class Core>
CosimStimulus<Core> vector_stimulus(const VectorCase& vc, int frames) {
  CosimStimulus<Core> s;
  const auto px = to_tdata<Core>(vc.input);
  for (int k = 0; k < frames; ++k)
    s.frames.push_back(frame_of<Core>(px, vc.input.cols, vc.input.rows));
  s.out_width = vc.core.lut.width;
  s.out_height = vc.core.lut.height;
  if (Core::kCoordSource == rtl::CoordSource::kLutStream) {
    s.lut_words = lut_words(vc.core.lut);
    s.lut_frames = frames;
  } else {
    const rtl::GeneratorConfig g = rtl::generator_config_of(vc.core);
    if (g.source != Core::kCoordSource)
      throw std::runtime_error(vc.name + ": generator not the core's (" + g.note + ")");
    s.gen_fields = g.fields;
    s.mesh_words = g.mesh;
    s.mesh_frames = frames;
    s.gen_table = g.table;
  }
  s.regs = {vc.input.cols,
            vc.input.rows,
            vc.core.lut.width,
            vc.core.lut.height,
            vc.core.regs.line_rows,
            vc.core.regs.latency_rows,
            rtl::PixelPack<typename Core::Pixel>::splat(vc.core.regs.border)};
  return s;
}

template <class Core>
void expect_frames_equal(const CosimOutcome<Core>& r, const cv::Mat& want_img, std::size_t frames,
                         const std::string& name) {
  const auto want = to_tdata<Core>(want_img);
  ASSERT_EQ(r.frames.size(), frames) << name;
  for (std::size_t k = 0; k < frames; ++k) {
    std::size_t bad = 0;
    std::ostringstream first;
    for (std::size_t i = 0; i < want.size(); ++i)
      if (r.frames[k][i] != want[i] && bad++ < 8)
        first << "  (" << i % static_cast<std::size_t>(want_img.cols) << ","
              << i / static_cast<std::size_t>(want_img.cols) << "): rtl 0x" << std::hex
              << std::uint64_t{r.frames[k][i]} << " expected 0x" << std::uint64_t{want[i]}
              << std::dec << "\n";
    EXPECT_EQ(bad, 0u) << name << " frame " << k << ": " << bad << " differing pixels\n"
                       << first.str();
  }
}

// Back to back with a ready output (the run_rtl_model shape), then two frames with blanking,
// random output backpressure and a gappy LUT stream.
template <class Core>
void run_vector(const VectorCase& vc) {
  {
    const CosimOutcome<Core> r = rtl::run_cosim(vector_stimulus<Core>(vc, 1));
    expect_lockstep(r, vc.name + " back to back");
    expect_frames_equal(r, vc.expected, 1, vc.name + " back to back");
  }
  CosimStimulus<Core> s = vector_stimulus<Core>(vc, 2);
  s.timing = rtl::parse_timing(std::to_string(vc.input.cols) + "x" + std::to_string(vc.input.rows) +
                               "+24+3");
  const std::uint32_t seed = 1000u + static_cast<std::uint32_t>(vc.input.cols);
  s.out_ready = rtl::parse_ready_pattern("random:0.8:" + std::to_string(seed));
  s.lut_valid_probability = 0.9;
  s.lut_seed = seed + 1;
  s.mesh_valid_probability = 0.9;
  s.mesh_seed = seed + 2;
  SCOPED_TRACE("out_ready random:0.8:" + std::to_string(seed) + ", LUT TVALID p = 0.9 seed " +
               std::to_string(seed + 1) + ", mesh TVALID p = 0.9 seed " + std::to_string(seed + 2));
  const CosimOutcome<Core> r = rtl::run_cosim(s);
  expect_lockstep(r, vc.name + " timed");
  expect_frames_equal(r, vc.expected, 2, vc.name + " timed");
}

class VerilogVector : public ::testing::TestWithParam<std::string> {};

// Every golden vector through the Verilated core of its format; a generator vector (poly,
// radial, mesh) also through the RTL generator of its mode (MODE 1, 2, 3) with its generator
// registers, radial table or mesh node stream. A generator vector whose pixel format and preset
// has no Verilated generator core fails (rtl/CMakeLists.txt builds one for every such vector).
TEST_P(VerilogVector, EqualsModelCycleForCycleAndExpectedOutput) {
  VectorCase vc;
  vc.name = GetParam();
  const fs::path dir = kVectors / vc.name;
  vc.core = load_core((dir / "core.json").string());
  ASSERT_TRUE(vc.core.pixel.has_value());
  vc.input = read_image((dir / "input.png").string());
  if (vc.core.tone && !vc.core.tone_bypass) {
    // A tone case's expected.hex is the curve's output: here the core alone, checked against the
    // HLS model of the core; the whole RTL chain (core + rtl/ldc_tone.sv) replays the curve and
    // the statistics in test_verilog_tone.cpp.
    vc.expected = run_hls_model(vc.input, *vc.core.pixel, vc.core.lut, vc.core.regs).image;
  } else {
    vc.expected = frame_from_hex(read_file_text((dir / "expected.hex").string()), vc.core.lut.width,
                                 vc.core.lut.height, pixel_kind_name(*vc.core.pixel));
  }
  const bool cv = vc.core.lut.format.preset == Preset::kOpenCV;
  const PixelKind px = *vc.core.pixel;
  if (vc.core.mode != CoordMode::kLut) {
    const rtl::GeneratorConfig g = rtl::generator_config_of(vc.core);
    ASSERT_NE(g.source, rtl::CoordSource::kLutStream) << vc.name << ": " << g.note;
    const std::string missing = "no RTL " + coord_mode_name(vc.core.mode) +
                                " generator core is Verilated for " + pixel_kind_name(px) +
                                (cv ? " opencv" : " default") + " (rtl/CMakeLists.txt)";
    SCOPED_TRACE("RTL " + coord_mode_name(vc.core.mode) + " generator");
    if (vc.core.mode == CoordMode::kPoly) {
      ASSERT_EQ(px, PixelKind::kMono8) << missing;
      if (cv)
        run_vector<Mono8CvPoly>(vc);
      else
        run_vector<Mono8Poly>(vc);
    } else if (vc.core.mode == CoordMode::kRadial) {
      if (px == PixelKind::kMono8 && cv)
        run_vector<Mono8CvRadial>(vc);
      else if (px == PixelKind::kMono8)
        run_vector<Mono8Radial>(vc);
      else if (px == PixelKind::kRgb8 && !cv)
        run_vector<Rgb8Radial>(vc);
      else
        ADD_FAILURE() << missing;
    } else if (vc.core.mode == CoordMode::kMesh) {
      if (px == PixelKind::kMono8 && cv)
        run_vector<Mono8CvMesh>(vc);
      else if (px == PixelKind::kMono8)
        run_vector<Mono8Mesh>(vc);
      else if (px == PixelKind::kMono12 && !cv)
        run_vector<Mono12Mesh>(vc);
      else
        ADD_FAILURE() << missing;
    }
  }
  switch (*vc.core.pixel) {
    case PixelKind::kMono8:
      return cv ? run_vector<Mono8Cv>(vc) : run_vector<Mono8>(vc);
    case PixelKind::kRgb8:
      return cv ? run_vector<Rgb8Cv>(vc) : run_vector<Rgb8>(vc);
    case PixelKind::kMono10:
      ASSERT_FALSE(cv) << "no mono10 opencv core is Verilated";
      return run_vector<Mono10>(vc);
    case PixelKind::kMono12:
      return cv ? run_vector<Mono12Cv>(vc) : run_vector<Mono12>(vc);
  }
}

INSTANTIATE_TEST_SUITE_P(AllCases, VerilogVector, ::testing::ValuesIn(vector_cases()));

// A random small configuration: image, LUT (fractional coordinates around and outside the
// source, some "outside" codes), N, L, border, timing, output and LUT handshake patterns.
template <class Core>
CosimStimulus<Core> random_stimulus(std::uint32_t seed) {
  using P = typename Core::Prec;
  using Px = typename Core::Pixel;
  std::mt19937 rng(seed);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  CosimStimulus<Core> s;
  const int w = uni(4, 40), h = uni(3, 24), ow = uni(2, 40), oh = uni(2, 24);
  const int frames = uni(1, 3);
  std::vector<typename Core::Tdata> px(static_cast<std::size_t>(w * h));
  for (auto& p : px) {
    std::uint32_t d = 0;
    for (int c = 0; c < Px::kChannels; ++c)
      d |= static_cast<std::uint32_t>(uni(0, static_cast<int>(Px::kMaxSample)))
           << (c * Px::kPadBits);
    p = static_cast<typename Core::Tdata>(d);
  }
  for (int k = 0; k < frames; ++k) s.frames.push_back(frame_of<Core>(px, w, h));
  constexpr int kF = P::kCoordFracBits;
  constexpr int kCoordBits = hw::LutFormat<P>::kCoordBits;
  const std::uint64_t mask = (std::uint64_t{1} << kCoordBits) - 1;
  const std::int64_t outside = hw::LutFormat<P>::kOutsideRaw;
  const int spread = uni(0, 3);  // rows of vertical displacement
  for (int v = 0; v < oh; ++v)
    for (int u = 0; u < ow; ++u) {
      std::int64_t x = static_cast<std::int64_t>(uni(-3 * (1 << kF), (w + 2) << kF));
      std::int64_t y = static_cast<std::int64_t>(v * h / oh) * (std::int64_t{1} << kF) +
                       uni(-spread * (1 << kF), spread << kF);
      if (uni(0, 30) == 0) x = y = outside;
      s.lut_words.push_back((static_cast<std::uint64_t>(x) & mask) |
                            ((static_cast<std::uint64_t>(y) & mask) << kCoordBits));
    }
  s.lut_frames = frames;
  s.out_width = ow;
  s.out_height = oh;
  const int n = uni(2, 12);
  s.regs = {w,
            h,
            ow,
            oh,
            n,
            uni(0, n),
            rtl::PixelPack<Px>::splat(static_cast<std::uint32_t>(uni(0, 255)))};
  if (uni(0, 1))
    s.timing = rtl::parse_timing(std::to_string(w) + "x" + std::to_string(h) + "+" +
                                 std::to_string(uni(0, 30)) + "+" + std::to_string(uni(0, 6)));
  s.out_ready = rtl::parse_ready_pattern("random:0." + std::to_string(uni(3, 9)) + ":" +
                                         std::to_string(seed));
  s.lut_valid_probability = uni(0, 1) ? 1.0 : 0.7;
  s.lut_seed = seed * 7u + 3u;
  return s;
}

template <class Core>
void run_random(std::uint32_t first, std::uint32_t last, const char* core) {
  for (std::uint32_t seed = first; seed <= last; ++seed) {
    SCOPED_TRACE(std::string(core) + " seed " + std::to_string(seed));
    const CosimOutcome<Core> r = rtl::run_cosim(random_stimulus<Core>(seed));
    expect_lockstep(r, std::string(core) + " random seed " + std::to_string(seed));
    if (r.mismatch) break;
  }
}

// A random polynomial generator configuration: sizes, N, L, border, timing, backpressure and
// the 18 generator words, plausible lens values (centre near the middle, X of order 1 at the
// border, P near 1, small tangential terms, affine step onto the source), and in one field set
// in four one to three words fully random 32-bit (saturation of X, s, the Horner accumulator, P,
// dx, the coordinate; the "outside" rule; bits above each field's width). Two more field sets are
// committed after output frames 1 and 2 (registers travel with the frame descriptors).
template <class Core>
CosimStimulus<Core> random_poly_stimulus(std::uint32_t seed) {
  using Px = typename Core::Pixel;
  std::mt19937 rng(seed);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  CosimStimulus<Core> s;
  const int w = uni(4, 40), h = uni(3, 24), ow = uni(2, 40), oh = uni(2, 24);
  const int frames = uni(1, 3);
  std::vector<typename Core::Tdata> px(static_cast<std::size_t>(w * h));
  for (auto& p : px) p = static_cast<typename Core::Tdata>(uni(0, 255));
  for (int k = 0; k < frames; ++k) s.frames.push_back(frame_of<Core>(px, w, h));
  s.out_width = ow;
  s.out_height = oh;
  auto fields = [&]() {
    auto sym = [&](int mag) { return static_cast<std::uint32_t>(uni(-mag, mag)); };
    // X = (u - cu) gx 2^-shx with gx in [0.5, 1.5]: 2^shx ~ size keeps |X| below about 1.5.
    auto shift_for = [&](int size) {
      int b = 0;
      while ((1 << b) < size) ++b;
      return std::max(0, std::min(15, b + uni(-1, 0)));
    };
    const int shx = shift_for(ow), shy = shift_for(oh);
    std::vector<std::uint32_t> f = {
        static_cast<std::uint32_t>(ow * 128 + uni(-400, 400)),             // cu: Q13.8, near ow / 2
        static_cast<std::uint32_t>(oh * 128 + uni(-400, 400)),             // cv
        static_cast<std::uint32_t>(uni(1 << 16, 3 << 16)),                 // gx: UQ1.17
        static_cast<std::uint32_t>(uni(1 << 16, 3 << 16)),                 // gy
        static_cast<std::uint32_t>(shx),                                   // shx
        static_cast<std::uint32_t>(shy),                                   // shy
        static_cast<std::uint32_t>(uni(1 << 24, (1 << 27) - 1)),           // s_limit: UQ3.24
        sym(1 << 19),                                                      // q1: Q1.23
        sym(1 << 19),                                                      // q2
        static_cast<std::uint32_t>(w * 1024 + uni(-3000, 3000)),           // fx: UQ13.11, ~ w / 2
        static_cast<std::uint32_t>(h * 1024 + uni(-3000, 3000)),           // fy
        static_cast<std::uint32_t>(w * 512 + uni(-2000, 2000)),            // ox: Q14.10, ~ w / 2
        static_cast<std::uint32_t>(h * 512 + uni(-2000, 2000)),            // oy
        static_cast<std::uint32_t>((1 << 22) + uni(-(1 << 20), 1 << 20)),  // c0: Q4.22 ~ 1
        sym(1 << 20),                                                      // c1
        sym(1 << 19),                                                      // c2
        sym(1 << 18),                                                      // c3
        sym(1 << 18)};                                                     // c4
    // One configuration in four: one to three words fully random.
    if (uni(0, 3) == 0)
      for (int k = uni(1, 3); k > 0; --k)
        f[static_cast<std::size_t>(uni(0, static_cast<int>(f.size()) - 1))] =
            static_cast<std::uint32_t>(rng());
    return f;
  };
  s.gen_fields = fields();
  s.gen_updates = {fields(), fields()};
  const int n = uni(2, 12);
  s.regs = {w,
            h,
            ow,
            oh,
            n,
            uni(0, n),
            rtl::PixelPack<Px>::splat(static_cast<std::uint32_t>(uni(0, 255)))};
  if (uni(0, 1))
    s.timing = rtl::parse_timing(std::to_string(w) + "x" + std::to_string(h) + "+" +
                                 std::to_string(uni(0, 30)) + "+" + std::to_string(uni(0, 6)));
  s.out_ready = rtl::parse_ready_pattern("random:0." + std::to_string(uni(3, 9)) + ":" +
                                         std::to_string(seed));
  return s;
}

// Totals over a seed range of one generator core, each seed in lockstep with the cycle model.
struct GenTotals {
  std::uint64_t out = 0, outside = 0, partial = 0, node_waits = 0;
};

// Runs seeds first..last of `stimulus` (poly, radial or mesh) and requires that the generated
// words exercise real coordinates, not only the "outside" code (it prints the counts).
template <class Core, class Stimulus>
GenTotals run_random_generator(std::uint32_t first, std::uint32_t last, const char* core,
                               const char* kind, Stimulus stimulus) {
  GenTotals t;
  for (std::uint32_t seed = first; seed <= last; ++seed) {
    SCOPED_TRACE(std::string(core) + " " + kind + " seed " + std::to_string(seed));
    const CosimOutcome<Core> r = rtl::run_cosim(stimulus(seed));
    expect_lockstep(r, std::string(core) + " random " + kind + " seed " + std::to_string(seed));
    if (r.mismatch) break;
    t.out += r.stats.out_pixels;
    t.outside += r.stats.outside_pixels;
    t.partial += r.stats.partial_pixels;
    t.node_waits += r.stats.mesh_node_wait_cycles;
  }
  std::printf(
      "%s random %s: %llu output pixels, %llu outside, %llu partial, %llu node waits\n", core, kind,
      static_cast<unsigned long long>(t.out), static_cast<unsigned long long>(t.outside),
      static_cast<unsigned long long>(t.partial), static_cast<unsigned long long>(t.node_waits));
  EXPECT_LT(t.outside * 2, t.out) << core << ": most generated words are outside the source";
  EXPECT_GT(t.partial, 0u) << core;
  return t;
}

template <class Core>
void run_random_poly(std::uint32_t first, std::uint32_t last, const char* core) {
  run_random_generator<Core>(first, last, core, "poly", random_poly_stimulus<Core>);
}

// The polynomial generator core (MODE 1) in lockstep with the cycle model's generator.
TEST(VerilogCosim, SeededRandomPolyGenerator) {
  run_random_poly<Mono8Poly>(401, 440, "mono8 default");
  run_random_poly<Mono8CvPoly>(501, 520, "mono8 opencv");
}

// A random radial-table configuration: the poly case's sizes, timing and 13 common fields (the
// same plausible values, s_limit below 1 except in the fully random sets) and a table of 257
// entries P(s) near 1 (a smooth random curve; in one table in four one to three entries fully
// random, the rest of their words above the entry width random too), three frames. Two more
// field sets and tables are committed after output frames 1 and 2: the double-buffered table
// switches bank at those SOFs while the previous frame's last words are still in the generator.
template <class Core>
CosimStimulus<Core> random_radial_stimulus(std::uint32_t seed) {
  CosimStimulus<Core> s = random_poly_stimulus<Core>(seed);
  std::mt19937 rng(seed * 31u + 7u);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  constexpr int kEntries = hw::RadialTableFormatDefault::kEntries;
  constexpr int kFrac = hw::RadialTableFormatDefault::kTableFracBits;
  auto fields = [&](std::vector<std::uint32_t> f) {
    f.resize(13);  // the common fields (the poly coefficients dropped)
    if (uni(0, 3) != 0)
      f[6] = static_cast<std::uint32_t>(uni(1 << 22, (1 << 24) - 1));  // s_limit < 1
    return f;
  };
  auto table = [&]() {
    std::vector<std::uint32_t> t(static_cast<std::size_t>(kEntries));
    const int a = uni(-(1 << 19), 1 << 19), b = uni(-(1 << 18), 1 << 18);
    for (int k = 0; k < kEntries; ++k) {
      const double x = k / static_cast<double>(kEntries - 1);
      const double p = (1 << kFrac) + a * x + b * x * x + uni(-300, 300);
      t[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(static_cast<std::int32_t>(p));
    }
    if (uni(0, 3) == 0)
      for (int k = uni(1, 3); k > 0; --k)
        t[static_cast<std::size_t>(uni(0, kEntries - 1))] = static_cast<std::uint32_t>(rng());
    return t;
  };
  s.gen_fields = fields(s.gen_fields);
  for (auto& u : s.gen_updates) u = fields(u);
  // Three frames: the table committed after output frame 1 is taken at frame 2's SOF while
  // frame 1's last words are still in the generator (two banks in use at once).
  while (s.frames.size() < 3) s.frames.push_back(s.frames.front());
  s.gen_table = table();
  s.gen_table_updates = {table(), uni(0, 1) ? table() : std::vector<std::uint32_t>()};
  return s;
}

template <class Core>
void run_random_radial(std::uint32_t first, std::uint32_t last, const char* core) {
  run_random_generator<Core>(first, last, core, "radial", random_radial_stimulus<Core>);
}

// The radial-table generator core (MODE 2) in lockstep with the cycle model's generator.
TEST(VerilogCosim, SeededRandomRadialGenerator) {
  run_random_radial<Mono8Radial>(601, 640, "mono8 default");
  run_random_radial<Mono8CvRadial>(661, 680, "mono8 opencv");
}

// A random mesh generator configuration: sizes, N, L, border, timing, output backpressure,
// s_axis_mesh TVALID probability, the spacing m = 2 + seed mod 6 (every spacing; one seed in
// nine an out-of-range m, the configuration error: all "outside", no node read) and the nodes:
// offsets onto the source (the output grid scaled to the source, +-2 px of noise, new noise in
// every frame) and in one configuration in four some fully random node words (saturation of the
// coordinate, "outside"). Three frames; after output frames 1 and 2 a new spacing is written and
// committed while frames are in flight (it travels in the frame descriptor). The node stream
// does not know which frame takes a commit, so the new spacing is one with the same node grid
// (rows x cols) as m where there is one (e.g. m = 5, 6, 7 on a frame within 32 x 32, m = 4 and
// 5 within 17 x 17: the same nodes, other cell offsets a, b), an out-of-range one for an
// out-of-range m, and m again otherwise.
template <class Core>
CosimStimulus<Core> random_mesh_stimulus(std::uint32_t seed) {
  using Px = typename Core::Pixel;
  std::mt19937 rng(seed);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  CosimStimulus<Core> s;
  const int w = uni(4, 40), h = uni(3, 24), ow = uni(2, 48), oh = uni(2, 24);
  uni(1, 3);  // (the frame count of the seeds before the spacing updates: the stimulus is kept)
  const int frames = 3;
  std::vector<typename Core::Tdata> px(static_cast<std::size_t>(w * h));
  for (auto& p : px)
    p = static_cast<typename Core::Tdata>(uni(0, static_cast<int>(Px::kMaxSample)));
  for (int k = 0; k < frames; ++k) s.frames.push_back(frame_of<Core>(px, w, h));
  s.out_width = ow;
  s.out_height = oh;
  int m = 2 + static_cast<int>(seed % 6);
  if (seed % 9 == 0) m = uni(0, 1);
  s.gen_fields = {static_cast<std::uint32_t>(m)};
  std::mt19937 rng_next(seed * 13u + 5u);  // frames 1, 2 and the updates
  if (m >= 2) {
    const int cols = ((ow - 1) >> m) + 2, rows = ((oh - 1) >> m) + 2;
    const bool wild = uni(0, 3) == 0;
    constexpr std::uint64_t kMask = (std::uint64_t{1} << 18) - 1;
    for (int k = 0; k < frames; ++k) {
      std::mt19937& r = k == 0 ? rng : rng_next;
      auto noise = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(r); };
      for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) {
          const double ux = i << m, vy = j << m;
          const double dx = ux * (w - 1) / std::max(ow - 1, 1) - ux + noise(-128, 128) / 64.0;
          const double dy = vy * (h - 1) / std::max(oh - 1, 1) - vy + noise(-128, 128) / 64.0;
          std::uint64_t word = (static_cast<std::uint64_t>(std::llround(dx * 64)) & kMask) |
                               ((static_cast<std::uint64_t>(std::llround(dy * 64)) & kMask) << 18);
          if (wild && noise(0, 7) == 0)
            word = ((std::uint64_t{r()} << 32) | r()) & ((std::uint64_t{1} << 36) - 1);
          s.mesh_words.push_back(word);
        }
    }
    s.mesh_frames = 1;  // the three frames' nodes, one after the other
  }
  // The spacings with the same node grid as m (m itself included).
  std::vector<int> same_grid;
  for (int q = 0; q <= 7; ++q)
    if (m < 2 ? q < 2
              : q >= 2 && ((ow - 1) >> q) == ((ow - 1) >> m) && ((oh - 1) >> q) == ((oh - 1) >> m))
      same_grid.push_back(q);
  for (int k = 0; k < 2; ++k) {
    const int q =
        same_grid[std::uniform_int_distribution<std::size_t>(0, same_grid.size() - 1)(rng_next)];
    s.gen_updates.push_back({static_cast<std::uint32_t>(q)});
  }
  const int n = uni(2, 12);
  s.regs = {w,
            h,
            ow,
            oh,
            n,
            uni(0, n),
            rtl::PixelPack<Px>::splat(static_cast<std::uint32_t>(uni(0, 255)))};
  if (uni(0, 1))
    s.timing = rtl::parse_timing(std::to_string(w) + "x" + std::to_string(h) + "+" +
                                 std::to_string(uni(0, 30)) + "+" + std::to_string(uni(0, 6)));
  s.out_ready = rtl::parse_ready_pattern("random:0." + std::to_string(uni(3, 9)) + ":" +
                                         std::to_string(seed));
  s.mesh_valid_probability = uni(0, 2) == 0 ? 1.0 : uni(2, 9) / 10.0;
  s.mesh_seed = seed + 7;
  return s;
}

// Seeds first..last of the mesh core; prints how many seeds commit a different spacing while
// frames are in flight (and requires some).
template <class Core>
void run_random_mesh(std::uint32_t first, std::uint32_t last, const char* core) {
  unsigned changed = 0;
  const GenTotals t =
      run_random_generator<Core>(first, last, core, "mesh", [&](std::uint32_t seed) {
        CosimStimulus<Core> s = random_mesh_stimulus<Core>(seed);
        bool differs = false;
        for (const auto& u : s.gen_updates) differs = differs || u != s.gen_fields;
        changed += differs ? 1u : 0u;
        return s;
      });
  std::printf("%s random mesh: %u of %u seeds commit a new spacing while frames are in flight\n",
              core, changed, last - first + 1);
  EXPECT_GT(t.node_waits, 0u) << core << ": the node stream never held the generator back";
  EXPECT_GT(changed * 4, last - first + 1) << core << ": too few spacing changes";
}

// The mesh generator core (MODE 3, nodes on s_axis_mesh) in lockstep with the cycle model's.
TEST(VerilogCosim, SeededRandomMeshGenerator) {
  run_random_mesh<Mono8Mesh>(601, 654, "mono8 default");
  run_random_mesh<Mono8CvMesh>(701, 718, "mono8 opencv");
  run_random_mesh<Mono12Mesh>(801, 808, "mono12 default");
}

TEST(VerilogCosim, SeededRandomConfigurations) {
  run_random<Mono8>(1, 40, "mono8 default");
  run_random<Mono8Cv>(101, 115, "mono8 opencv");
  run_random<Rgb8>(201, 215, "rgb8 default");
  run_random<Mono12Cv>(301, 310, "mono12 opencv");
}

// Broken input streams (docs/rtl-model.md, "Broken streams"), each followed by a clean frame;
// coordinates from s_axis_lut, or from the core's generator programmed with `gen_fields`.
template <class Core>
void run_broken_streams(const std::vector<std::uint32_t>& gen_fields) {
  using Fr = typename CosimStimulus<Core>::Frame;
  using Beat = typename rtl::VideoSource<Core>::Beat;
  using Td = typename Core::Tdata;
  const int w = 16, h = 8;
  std::vector<Td> px(static_cast<std::size_t>(w * h));
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<Td>((i * 37u + 11u) & 0xFF);
  struct Case {
    const char* name;
    std::function<void(Fr&)> edit;
  };
  const std::vector<Case> cases = {
      {"early TLAST",
       [](Fr& f) {
         f.line_beats.assign(8, 16);
         f.line_beats[3] = 10;
       }},
      {"late TLAST",
       [](Fr& f) {
         f.line_beats.assign(8, 16);
         f.line_beats[2] = 21;
       }},
      {"missing TLAST",
       [](Fr& f) {
         f.edit = [](int line, int col, Beat& b) {
           if (line == 4 && col == 15) b.last = false;
           return true;
         };
       }},
      {"missing SOF",
       [](Fr& f) {
         f.edit = [](int line, int col, Beat& b) {
           if (line == 0 && col == 0) b.user = false;
           return true;
         };
       }},
      {"SOF inside a line",
       [](Fr& f) {
         f.edit = [](int line, int col, Beat& b) {
           if (line == 3 && col == 5) b.user = true;
           return true;
         };
       }},
      {"missing lines", [](Fr& f) { f.height = 5; }},
      {"extra lines",
       [](Fr& f) {
         f.pixels.resize(16 * 11);
         f.height = 11;
       }},
      {"dropped beats",
       [](Fr& f) {
         f.edit = [](int line, int col, Beat&) { return !(line == 2 && (col == 3 || col == 4)); };
       }},
  };
  for (const Case& c : cases) {
    for (const char* timing : {"", "16x8+6+2"}) {
      SCOPED_TRACE(std::string(c.name) + " timing " + (*timing ? timing : "back-to-back"));
      CosimStimulus<Core> s;
      Fr broken = frame_of<Core>(px, w, h);
      c.edit(broken);
      s.frames = {frame_of<Core>(px, w, h), broken, frame_of<Core>(px, w, h)};
      if (*timing) s.timing = rtl::parse_timing(timing);
      s.out_width = 14;
      s.out_height = 7;
      s.gen_fields = gen_fields;
      if (gen_fields.empty())
        for (int v = 0; v < 7; ++v)
          for (int u = 0; u < 14; ++u) {
            const std::uint64_t x = static_cast<std::uint64_t>(u * 2200 + 700);
            const std::uint64_t y = static_cast<std::uint64_t>(v * 2100 + 1500);
            s.lut_words.push_back(x | (y << 23));
          }
      // A SOF inside a line cuts the broken frame and starts one more frame with it.
      s.lut_frames = std::string(c.name) == "SOF inside a line" ? 4 : 3;
      s.regs = {w, h, 14, 7, 6, 3, 0x40};
      s.out_ready = rtl::parse_ready_pattern("random:0.85:77");
      const CosimOutcome<Core> r = rtl::run_cosim(s);
      expect_lockstep(r, c.name);
    }
  }
}

TEST(VerilogCosim, BrokenStreams) {
  run_broken_streams<Mono8>({});
}

// The same broken streams with the poly generator core: a mild barrel lens on the 16 x 8 source
// (centre (7, 3.5), X = du / 8, P = 1 + 0.05 s, source x = 8 + 8 dx, y = 4 + 8 dy).
TEST(VerilogCosim, BrokenStreamsPolyGenerator) {
  const std::vector<std::uint32_t> fields = {
      7 * 256,         896,      1u << 17, 1u << 17, 3,        3,
      (1u << 27) - 1u, 0,        0,        8 * 2048, 8 * 2048, 8 * 1024,
      4 * 1024,        1u << 22, 209715,   0,        0,        0};
  run_broken_streams<Mono8Poly>(fields);
}

// Register-file timing edge cases (testbench/rtl_model/commit_timing_case.h; the cycle model's
// expected values are in test_rtl_model.cpp): a COMMIT, a failing COMMIT and a shadow write in
// the clock that accepts a SOF and in the clock before, every port compared at every clock.
TEST(VerilogCosim, CommitAtTheStartOfFrameClock) {
  namespace ct = rtl::commit_timing;
  for (ct::Kind kind : {ct::Kind::kCommit, ct::Kind::kCommitBad, ct::Kind::kShadowWrite})
    for (int offset : {-1, 0}) {
      SCOPED_TRACE("case " + std::to_string(static_cast<int>(kind)) + " offset " +
                   std::to_string(offset));
      const ct::Outcome rtl = ct::run<Mono8>(kind, offset);
      const ct::Outcome model = ct::run<rtl::RtlCore<PixelMono8, PrecisionDefault>>(kind, offset);
      EXPECT_TRUE(rtl.finished);
      EXPECT_EQ(rtl.sof1_step, model.sof1_step);
      EXPECT_EQ(rtl.control_after_sof1, model.control_after_sof1);
      EXPECT_EQ(rtl.active_border_after_sof1, model.active_border_after_sof1);
      EXPECT_EQ(rtl.active_rows_after_sof1, model.active_rows_after_sof1);
      EXPECT_EQ(rtl.shadow_border_after_sof1, model.shadow_border_after_sof1);
      EXPECT_EQ(rtl.frames_in, model.frames_in);
      EXPECT_EQ(rtl.status, model.status);
      EXPECT_EQ(rtl.first_pixel, model.first_pixel);
    }
}

// A radial-table write in the SOF clock (and one before and after) with a COMMIT pending, the
// case of RtlGenerators.RadialTableWriteInTheSofClockGoesToTheInactiveBank
// (testbench/rtl_model/gen_switch_case.h) on the Verilated rgb8 radial core in lockstep with the
// cycle model (every port every clock; the first mismatching clock is reported), and every frame
// against the HLS model with the table that frame must use.
TEST(VerilogCosim, RadialTableWriteInTheSofClock) {
  namespace gs = rtl::gen_switch;
  const gs::RadialCase rc = gs::radial_case();
  for (int offset : {-1, 0, 1}) {
    const gs::Outcome<Rgb8Radial> o = gs::run_radial<Rgb8Radial, PixelRgb8>(rc, offset);
    const std::string e = gs::check_radial<PixelRgb8>(rc, o, offset);
    EXPECT_TRUE(e.empty()) << "table write at SOF " << (offset >= 0 ? "+" : "") << offset << ":\n"
                           << e;
  }
}

// A mesh spacing change that changes the node count between frames in flight, the case of
// RtlGenerators.MeshNodeCountChangeBetweenFramesInFlight on the Verilated mono8 opencv mesh core
// in lockstep with the cycle model, and every frame against the HLS model.
TEST(VerilogCosim, MeshNodeCountChangeInFlight) {
  namespace gs = rtl::gen_switch;
  const gs::MeshCase mc = gs::mesh_case();
  for (std::uint32_t seed : {31u, 32u}) {
    SCOPED_TRACE("out_ready random:0.8:" + std::to_string(seed) + ", mesh TVALID p = 0.9 seed " +
                 std::to_string(seed + 1));
    const gs::Outcome<Mono8CvMesh> o = gs::run_mesh<Mono8CvMesh, PixelMono8>(mc, seed);
    const std::string e = gs::check_mesh<PixelMono8>(mc, o);
    EXPECT_TRUE(e.empty()) << "seed " << seed << ":\n" << e;
  }
}

// Random spacings and node grids (the draws of RtlGenerators.MeshNodeCountChangeOverRandomSpacings,
// seeds 901-906) on the Verilated core in lockstep with the cycle model.
TEST(VerilogCosim, MeshNodeCountChangeOverRandomSpacings) {
  namespace gs = rtl::gen_switch;
  const int max_delta = std::min(hw::kMeshMaxLog2 - gs::mesh_case().a.mesh.log2_spacing, 3);
  for (std::uint32_t seed = 901; seed <= 906; ++seed) {
    const gs::MeshDraw d = gs::mesh_draw(seed, max_delta);
    SCOPED_TRACE(d.what);
    const gs::MeshCase mc = gs::mesh_case(d.delta, d.oi, d.oj, d.swap);
    const gs::Outcome<Mono8CvMesh> o = gs::run_mesh<Mono8CvMesh, PixelMono8>(mc, seed);
    const std::string e = gs::check_mesh<PixelMono8>(mc, o);
    EXPECT_TRUE(e.empty()) << d.what << ":\n" << e;
  }
}

// Full-width lines (W = the build's MAX_WIDTH): each bank slot holds ceil(MAX_WIDTH/2) column
// pairs, so only a full-width frame uses a slot's last pair. The LUT reads integer coordinates at
// the first and last column pairs of rows that share their banks with rows two apart (resident
// together with N = 8), so a bank address that lets one slot's last pair reach the next slot's
// first one (a base table off by one) overwrites pixels still to be read. Oracles: the cycle
// model (every port, every clock) and the source pixel itself (integer coordinates: the tap,
// weight 0 on the others). kH rows: every slot of the build is written at least once.
template <class Core>
void expect_full_width_lines_keep_last_pairs(int kH, std::uint32_t seed) {
  const int kW = Core::kRtlMaxWidth;
  constexpr int kOutW = 6;
  const int kOutH = kH - 1;
  SCOPED_TRACE("build " + std::to_string(kW) + " x " + std::to_string(Core::kRtlMaxLineRows) +
               " rows, pixel seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::vector<Tdata> px(static_cast<std::size_t>(kW * kH));
  for (auto& p : px) p = static_cast<Tdata>(rng() & 0xFFu);
  CosimStimulus<Core> s;
  s.frames = {frame_of<Core>(px, kW, kH), frame_of<Core>(px, kW, kH)};
  constexpr int kF = PrecisionDefault::kCoordFracBits;
  constexpr int kCoordBits = hw::LutFormat<PrecisionDefault>::kCoordBits;
  const std::uint64_t mask = (std::uint64_t{1} << kCoordBits) - 1;
  const int cols[kOutW] = {0, 1, kW - 2, kW - 3, 2, kW / 2};
  for (int v = 0; v < kOutH; ++v)
    for (int u = 0; u < kOutW; ++u)
      s.lut_words.push_back(((static_cast<std::uint64_t>(cols[u]) << kF) & mask) |
                            (((static_cast<std::uint64_t>(v) << kF) & mask) << kCoordBits));
  s.lut_frames = 2;
  s.out_width = kOutW;
  s.out_height = kOutH;
  s.regs = {kW, kH, kOutW, kOutH, 8, 4, 0};
  s.out_ready = rtl::parse_ready_pattern("random:0.7:" + std::to_string(seed));
  const CosimOutcome<Core> r = rtl::run_cosim(s);
  expect_lockstep(r, "full-width lines");
  ASSERT_EQ(r.frames.size(), 2u);
  for (const auto& f : r.frames) {
    ASSERT_EQ(f.size(), static_cast<std::size_t>(kOutW * kOutH));
    int bad = 0;
    for (int v = 0; v < kOutH; ++v)
      for (int u = 0; u < kOutW; ++u) {
        const Tdata want = px[static_cast<std::size_t>(v * kW + cols[u])];
        const Tdata got = f[static_cast<std::size_t>(v * kOutW + u)];
        if (got != want && bad++ < 5)
          ADD_FAILURE() << "output (" << u << ", " << v << ") = source (" << cols[u] << ", " << v
                        << "): got " << int{got} << " want " << int{want};
      }
    EXPECT_EQ(bad, 0);
  }
}

// The package maxima: 2048 wide, slot stride 1024 (a power of two).
TEST(VerilogCosim, FullWidthLinesKeepEverySlotsLastColumnPair) {
  expect_full_width_lines_keep_last_pairs<Mono8>(8, 77);
}

// The synthesized hd64_mono8_default capacity: 1920 wide, 64 rows, slot stride 960 (the
// slot_base table of the 1920-wide builds, not a power of two); 66 rows use all 32 slots.
TEST(VerilogCosim, Hd64BuildKeepsEverySlotsLastColumnPair) {
  expect_full_width_lines_keep_last_pairs<Mono8Hd64>(66, 78);
}

// hd236_mono8_default: stride 960 over 118 slots (the slot table indexed by 7 bits); 238 rows
// use them all.
TEST(VerilogCosim, Hd236BuildKeepsEverySlotsLastColumnPair) {
  expect_full_width_lines_keep_last_pairs<Mono8Hd236>(238, 79);
}

// The register file: shadow writes without COMMIT never take effect, COMMIT applies at the next
// SOF, byte strobes, CLEAR, W1C status, SLVERR on read-only, unmapped and misaligned addresses.
TEST(VerilogCosim, RegisterFileAccesses) {
  rtl::Harness<Mono8> hs(rtl::RtlParams(), rtl::back_to_back_timing(), 4, 4, rtl::ReadyPattern());
  hs.reset();
  hs.write_reg(rtl::kRegInWidth, 0x12345678u);
  hs.write_reg(rtl::kRegBorder, 0xAABBCCDDu, 0x2);
  hs.write_reg(rtl::kRegLineRows, 300);
  hs.write_reg(rtl::kRegMaxWidth, 5);
  hs.write_reg(0x3FC, 1);
  hs.write_reg(rtl::kRegInHeight + 1, 1);
  hs.write_reg(rtl::kRegControl, rtl::kControlEnable | rtl::kControlCommit | rtl::kControlClear);
  hs.write_reg(rtl::kRegStatus, 0xFFFFFFFFu);
  for (std::uint32_t a = 0; a < 0x100; a += 4) hs.read_reg(a);
  hs.read_reg(0x002);
  hs.read_reg(0x1000);
  EXPECT_GT(hs.core.clocks_compared(), 100u);
  EXPECT_EQ(hs.core.register_reads(), 66u);
}

}  // namespace
}  // namespace ldc

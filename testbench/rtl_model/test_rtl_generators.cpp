// SPDX-License-Identifier: Apache-2.0
// The cycle-level coordinate generators of the cycle model (rtl_model/rtl_coord_gen.h): bit-exact
// with the HLS generators on every golden vector of their mode and on seeded random
// configurations, one pixel per clock at 640x480p60, shadow registers applied at the next SOF
// after COMMIT only, and a starved mesh stream flagged, counted and recovered from.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "host/flows/generate.h"
#include "host/flows/vectors.h"
#include "host/hw/coord_modes.h"
#include "host/hw/regmap.h"
#include "host/sim/hls_model.h"
#include "host/util/file_util.h"
#include "host/util/image_io.h"
#include "rtl_model/rtl_config.h"
#include "rtl_model/rtl_core.h"
#include "rtl_model/rtl_drivers.h"
#include "rtl_model/rtl_runner.h"
#include "rtl_model/rtl_timing.h"
#include "testbench/rtl_model/gen_switch_case.h"

namespace ldc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kVectors = fs::path(LDC_SOURCE_DIR) / "vectors";

std::vector<std::string> generator_cases() {
  std::vector<std::string> names;
  const json m = json::parse(read_file_text((kVectors / "manifest.json").string()));
  for (const auto& n : m.at("cases")) {
    const std::string name = n.get<std::string>();
    const json c = json::parse(read_file_text((kVectors / name / "core.json").string()));
    if (c.value("mode", std::string("lut")) != "lut") names.push_back(name);
  }
  return names;
}

/// Counts differing samples and prints the first ones with coordinates.
std::size_t count_diff(const cv::Mat& got, const cv::Mat& want, const std::string& what) {
  EXPECT_EQ(got.size(), want.size()) << what;
  EXPECT_EQ(got.type(), want.type()) << what;
  if (got.size() != want.size() || got.type() != want.type()) return 1;
  std::ostringstream first;
  std::size_t bad = 0;
  const int ch = want.channels();
  for (int v = 0; v < want.rows; ++v)
    for (int u = 0; u < want.cols; ++u)
      for (int c = 0; c < ch; ++c) {
        const int a = want.depth() == CV_16U ? got.ptr<std::uint16_t>(v)[u * ch + c]
                                             : got.ptr<std::uint8_t>(v)[u * ch + c];
        const int b = want.depth() == CV_16U ? want.ptr<std::uint16_t>(v)[u * ch + c]
                                             : want.ptr<std::uint8_t>(v)[u * ch + c];
        if (a != b && bad++ < 8)
          first << "  (" << u << "," << v << ") ch" << c << ": rtl " << a << " hls " << b << "\n";
      }
  EXPECT_EQ(bad, 0u) << what << ": " << bad << " differing samples; first:\n" << first.str();
  return bad;
}

rtl::CoordSource source_of(CoordMode m) {
  return m == CoordMode::kPoly     ? rtl::CoordSource::kPoly
         : m == CoordMode::kRadial ? rtl::CoordSource::kRadial
                                   : rtl::CoordSource::kMesh;
}

/// The generator's LUT for the core's (possibly edited) parameters, from the HLS generator.
QuantizedLut hls_generated_lut(const LoadedCore& core) {
  QuantizedLut lut;
  switch (core.mode) {
    case CoordMode::kPoly:
      lut = run_poly_generator(core.radial, core.gen_format);
      break;
    case CoordMode::kRadial:
      lut = run_radial_generator(core.radial, core.gen_format);
      break;
    case CoordMode::kMesh:
      lut = run_mesh_generator(core.mesh, core.gen_format);
      break;
    case CoordMode::kLut:
      lut = core.lut;
      break;
  }
  lut.format = core.lut.format;  // same F, B; keeps the preset tag
  return lut;
}

/// Runs the core's cycle-level generator on `frames` and checks each frame against the HLS
/// model (HLS generator LUT -> HLS core).
rtl::RtlRunResult expect_generator_bit_exact(const LoadedCore& core,
                                             const std::vector<cv::Mat>& frames, PixelKind kind,
                                             const std::string& what,
                                             rtl::RtlRunOptions opt = rtl::RtlRunOptions()) {
  opt.generator = rtl::generator_config_of(core);
  EXPECT_EQ(opt.generator.source, source_of(core.mode)) << what << ": " << opt.generator.note;
  const rtl::RtlRunResult r = rtl::run_rtl(frames, kind, core.lut, core.regs, opt);
  EXPECT_TRUE(r.finished) << what;
  EXPECT_EQ(r.lut_words_left, 0u) << what;
  EXPECT_EQ(r.stats.gen_latency, rtl::gen_latency(opt.generator.source)) << what;
  EXPECT_EQ(r.stats.gen_words, static_cast<std::uint64_t>(core.lut.width) *
                                   static_cast<std::uint64_t>(core.lut.height) * frames.size())
      << what;
  EXPECT_EQ(r.frames.size(), frames.size()) << what;
  const QuantizedLut lut = hls_generated_lut(core);
  for (std::size_t i = 0; i < frames.size() && i < r.frames.size(); ++i) {
    const HlsRun h = run_hls_model(frames[i], kind, lut, core.regs);
    count_diff(r.frames[i], h.image, what + " frame " + std::to_string(i));
  }
  return r;
}

TEST(RtlGenerators, GoldenVectorsBitExact) {
  const std::vector<std::string> cases = generator_cases();
  ASSERT_GE(cases.size(), 4u);
  bool seen[4] = {false, false, false, false};
  for (const std::string& name : cases) {
    const fs::path dir = kVectors / name;
    const LoadedCore core = load_core((dir / "core.json").string());
    seen[static_cast<int>(core.mode)] = true;
    const cv::Mat input = read_image((dir / "input.png").string());
    // With blanking the generator start-up (mesh: three node rows preloaded) is hidden: no
    // status bit beyond the map's own.
    rtl::RtlRunOptions timed;
    timed.timing = rtl::parse_timing("96x72+40+10");
    const rtl::RtlRunResult r =
        expect_generator_bit_exact(core, {input}, *core.pixel, name + " timed", timed);
    // Back to back (no blanking, as run_rtl_model): a mesh frame whose L x line period is shorter
    // than the node preload waits for it once per frame (input_stalled, mesh_underrun), and the
    // pixels are still exact.
    const rtl::RtlRunResult b2b = expect_generator_bit_exact(core, {input}, *core.pixel, name);
    EXPECT_EQ(b2b.flags & ~(rtl::kInformativeStatusBits | rtl::kStatusInputStalled |
                            rtl::kStatusMeshUnderrun),
              0u)
        << name << ": " << rtl::status_names(b2b.flags);
    if ((b2b.flags & rtl::kStatusMeshUnderrun) != 0)
      std::printf("%s back to back: L = %d rows, %llu underrun clocks (node preload)\n",
                  name.c_str(), core.regs.latency_rows,
                  static_cast<unsigned long long>(b2b.stats.mesh_underrun_cycles));
    // And against the committed expected output.
    const cv::Mat want =
        frame_from_hex(read_file_text((dir / "expected.hex").string()), core.lut.width,
                       core.lut.height, pixel_kind_name(*core.pixel));
    if (!r.frames.empty()) count_diff(r.frames[0], want, name + " vs expected.hex");
    // L = 0 (the shifted mesh) leaves no row period for the node preload: the first pixels wait
    // for it (mesh_underrun, counted); with L >= 1 it is hidden.
    const std::uint32_t allowed =
        rtl::kInformativeStatusBits |
        (core.regs.latency_rows == 0 ? std::uint32_t{rtl::kStatusMeshUnderrun} : 0u);
    EXPECT_EQ(r.flags & ~allowed, 0u) << name << ": " << rtl::status_names(r.flags);
    // run_rtl_model on the loaded core takes the same path.
    const HlsRun m = run_rtl_model(input, *core.pixel, core);
    count_diff(m.image, want, name + " run_rtl_model");
  }
  EXPECT_TRUE(seen[static_cast<int>(CoordMode::kPoly)]);
  EXPECT_TRUE(seen[static_cast<int>(CoordMode::kRadial)]);
  EXPECT_TRUE(seen[static_cast<int>(CoordMode::kMesh)]);
}

TEST(RtlGenerators, RandomConfigurationsBitExact) {
  for (const std::string& name : generator_cases()) {
    const fs::path dir = kVectors / name;
    const LoadedCore base = load_core((dir / "core.json").string());
    const cv::Mat input = read_image((dir / "input.png").string());
    for (std::uint32_t seed : {11u, 12u}) {
      std::mt19937 rng(seed);
      LoadedCore core = base;
      auto jitter = [&](std::int64_t v, int span) {
        return v + std::uniform_int_distribution<int>(-span, span)(rng);
      };
      if (core.mode == CoordMode::kPoly || core.mode == CoordMode::kRadial) {
        core.radial.cu = jitter(core.radial.cu, 300);
        core.radial.cv = jitter(core.radial.cv, 300);
        core.radial.q1 = jitter(core.radial.q1, 20000);
        core.radial.q2 = jitter(core.radial.q2, 20000);
        core.radial.ox = jitter(core.radial.ox, 2000);
        core.radial.oy = jitter(core.radial.oy, 2000);
        for (std::int64_t& c : core.radial.coef) c = jitter(c, 1 << 12);
        for (std::int64_t& t : core.radial.table) t = jitter(t, 1 << 10);
      } else {
        for (std::int64_t& d : core.mesh.dx) d = jitter(d, 40);
        for (std::int64_t& d : core.mesh.dy) d = jitter(d, 40);
      }
      core.lut = hls_generated_lut(core);
      std::printf("RandomConfigurationsBitExact: %s seed %u\n", name.c_str(), seed);
      expect_generator_bit_exact(core, {input}, *core.pixel,
                                 name + " seed " + std::to_string(seed));
    }
  }
}

/// A 640x480 core of the real lens in testbench/data in `mode`, written and loaded back.
LoadedCore lens_core_640(CoordMode mode) {
  GenerateRequest req;
  req.lens_path = LDC_SOURCE_DIR "/testbench/data/left_intrinsics.yml";
  req.border = 5;
  req.mode = mode;
  GeneratedCore gen = build_core(req);
  const std::string dir =
      std::string(LDC_BINARY_DIR) + "/test_rtl_generators_" + coord_mode_name(mode);
  make_directories(dir);
  write_core(gen, dir);
  return load_core(dir + "/core.json");
}

cv::Mat pattern(int w, int h, int k) {
  cv::Mat img(h, w, CV_8UC1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      img.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>((u * 3 + v * 5 + k * 17) % 251);
  return img;
}

TEST(RtlGenerators, SustainOnePixelPerClockAt640x480p60) {
  for (CoordMode mode : {CoordMode::kPoly, CoordMode::kRadial, CoordMode::kMesh}) {
    const LoadedCore core = lens_core_640(mode);
    ASSERT_EQ(core.src_width, 640);
    rtl::RtlRunOptions opt;
    opt.timing = rtl::parse_timing("640x480p60");
    const std::vector<cv::Mat> frames = {pattern(640, 480, 0), pattern(640, 480, 1)};
    const std::string what = "640x480p60 " + coord_mode_name(mode);
    const rtl::RtlRunResult r =
        expect_generator_bit_exact(core, frames, PixelKind::kMono8, what, opt);
    const rtl::RtlStats& s = r.stats;
    std::printf(
        "%s: latency %llu clocks (L = %d rows x 800 + %d), generator pipeline %d clocks, "
        "LUT FIFO hwm %d, mesh rows hwm %d, node waits %llu\n",
        what.c_str(), static_cast<unsigned long long>(s.latency_first), core.regs.latency_rows,
        rtl::kIssueToOutput, s.gen_latency, s.lut_fifo_hwm, s.mesh_rows_hwm,
        static_cast<unsigned long long>(s.mesh_node_wait_cycles));
    EXPECT_EQ(s.in_stall_cycles, 0u) << what;
    EXPECT_EQ(s.out_line_bubbles, 0u) << what;
    EXPECT_EQ(s.out_line_span_max, 640u) << what;
    EXPECT_EQ(s.lut_starved_cycles, 0u) << what;
    EXPECT_EQ(s.mesh_underrun_cycles, 0u) << what;
    EXPECT_EQ(s.latency_first,
              static_cast<std::uint64_t>(core.regs.latency_rows) * 800u + rtl::kIssueToOutput)
        << what;
    EXPECT_EQ(s.in_frame_period, 420000u) << what;
    EXPECT_EQ(s.out_frame_period, 420000u) << what;
    EXPECT_EQ(r.flags & ~rtl::kInformativeStatusBits, 0u)
        << what << ": " << rtl::status_names(r.flags);
    if (mode == CoordMode::kMesh) {
      EXPECT_EQ(s.mesh_rows_hwm, 3) << what;
      EXPECT_EQ(s.mesh_nodes, 2u * static_cast<std::uint64_t>(core.mesh.rows * core.mesh.cols))
          << what;
    }
  }
}

// ----- shadow registers --------------------------------------------------------------------------

using PolyCore = rtl::RtlCore<PixelMono8, hw::PrecisionDefault>;

/// A Harness with the poly golden vector's core programmed (COMMIT pending) and `n` frames queued.
struct PolyBench {
  LoadedCore a, b;  ///< the vector's registers, and the same with c0 changed
  cv::Mat input;
  rtl::GeneratorConfig ga, gb;
  std::unique_ptr<rtl::Harness<PolyCore>> hs;

  explicit PolyBench(int n) {
    const fs::path dir = kVectors / "mono8_poly_barrel_default";
    a = load_core((dir / "core.json").string());
    input = read_image((dir / "input.png").string());
    b = a;
    b.radial.coef[0] += std::int64_t{1} << 16;
    b.lut = hls_generated_lut(b);
    ga = rtl::generator_config_of(a);
    gb = rtl::generator_config_of(b);
    rtl::RtlParams p;
    p.coord_source = rtl::CoordSource::kPoly;
    hs = std::make_unique<rtl::Harness<PolyCore>>(p, rtl::parse_timing("96x72+40+10"), a.lut.width,
                                                  a.lut.height, rtl::ReadyPattern());
    hs->reset();
    write_fields(ga);
    rtl::RegisterSet r;
    r.in_width = input.cols;
    r.in_height = input.rows;
    r.out_width = a.lut.width;
    r.out_height = a.lut.height;
    r.line_rows = a.regs.line_rows;
    r.latency_rows = a.regs.latency_rows;
    r.border_word = a.regs.border;
    hs->configure(r);
    for (int k = 0; k < n; ++k) {
      rtl::VideoSource<PolyCore>::Frame f;
      f.width = input.cols;
      f.height = input.rows;
      for (int v = 0; v < input.rows; ++v)
        for (int u = 0; u < input.cols; ++u) f.pixels.push_back(input.at<std::uint8_t>(v, u));
      hs->video.add_frame(std::move(f));
    }
  }
  void write_fields(const rtl::GeneratorConfig& g) {
    for (std::size_t k = 0; k < g.fields.size(); ++k)
      ASSERT_EQ(hs->write_reg(rtl::kRegGenBase + 4u * static_cast<std::uint32_t>(k), g.fields[k]),
                rtl::kRespOkay);
  }
  void run_until_frames_in(std::uint64_t n) {
    for (int i = 0; i < 200000 && hs->core.stats().frames_in < n; ++i) hs->step();
    for (int i = 0; i < 2000; ++i) hs->step();  // well inside that frame
  }
  cv::Mat frame(std::size_t k) const {
    cv::Mat img(a.lut.height, a.lut.width, CV_8UC1);
    const auto& px = hs->sink.frames()[k];
    for (int v = 0; v < img.rows; ++v)
      for (int u = 0; u < img.cols; ++u)
        img.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(
            px[static_cast<std::size_t>(v) * static_cast<std::size_t>(img.cols) +
               static_cast<std::size_t>(u)]);
    return img;
  }
  cv::Mat hls(const LoadedCore& c) const {
    return run_hls_model(input, PixelKind::kMono8, c.lut, c.regs).image;
  }
};

TEST(RtlGenerators, ShadowCoefficientWithoutCommitHasNoEffect) {
  PolyBench t(3);
  ASSERT_NE(t.ga.fields, t.gb.fields);
  t.run_until_frames_in(1);
  t.write_fields(t.gb);  // no COMMIT
  ASSERT_TRUE(t.hs->run_until_idle(2000000));
  ASSERT_EQ(t.hs->sink.complete_frames(), 3u);
  const cv::Mat a = t.hls(t.a);
  for (std::size_t k = 0; k < 3; ++k) count_diff(t.frame(k), a, "frame " + std::to_string(k));
  // The shadow holds B, the active copy still A.
  const std::size_t c0 =
      t.ga.fields.size() - 1 - static_cast<std::size_t>(hw::PolyFormatDefault::kMaxDegree);
  EXPECT_EQ(t.hs->read_reg(rtl::kRegGenBase + 4u * static_cast<std::uint32_t>(c0)),
            t.gb.fields[c0]);
  EXPECT_EQ(t.hs->read_reg(rtl::kRegGenActiveBase + 4u * static_cast<std::uint32_t>(c0)),
            t.ga.fields[c0]);
}

TEST(RtlGenerators, CommitMidFrameAppliesAtTheNextFrameOnly) {
  PolyBench t(3);
  t.run_until_frames_in(2);
  t.write_fields(t.gb);
  ASSERT_EQ(t.hs->write_reg(rtl::kRegControl, rtl::kControlEnable | rtl::kControlCommit),
            rtl::kRespOkay);
  ASSERT_TRUE(t.hs->run_until_idle(2000000));
  ASSERT_EQ(t.hs->sink.complete_frames(), 3u);
  const cv::Mat a = t.hls(t.a), b = t.hls(t.b);
  cv::Mat d;
  cv::absdiff(a, b, d);
  ASSERT_GT(cv::countNonZero(d), 0) << "the changed coefficient must change the frame";
  count_diff(t.frame(0), a, "frame 0 (A)");
  count_diff(t.frame(1), a, "frame 1 (A: COMMIT written during it)");
  count_diff(t.frame(2), b, "frame 2 (B)");
}

// A radial-table write in the clock that accepts a SOF taking a COMMIT (and one clock before and
// after), table B committed and pending (testbench/rtl_model/gen_switch_case.h). Oracle: the HLS
// model with the table each frame must use by docs/rtl-model.md, "Register-file timing" (-1:
// frames A, B + X, B + X; 0 and +1: A, B, A + X); the co-simulation runs the same case in
// VerilogCosim.RadialTableWriteInTheSofClock.
TEST(RtlGenerators, RadialTableWriteInTheSofClockGoesToTheInactiveBank) {
  namespace gs = rtl::gen_switch;
  using Core = rtl::RtlCore<PixelRgb8, hw::PrecisionDefault>;
  const gs::RadialCase rc = gs::radial_case();
  for (int offset : {-1, 0, 1}) {
    const gs::Outcome<Core> o = gs::run_radial<Core, PixelRgb8>(rc, offset);
    const std::string e = gs::check_radial<PixelRgb8>(rc, o, offset);
    EXPECT_TRUE(e.empty()) << "table write at SOF " << (offset >= 0 ? "+" : "") << offset << ":\n"
                           << e;
  }
}

// A mesh spacing change that changes the node count (13 x 10 -> 7 x 6 -> 13 x 10 nodes) between
// back-to-back frames, the next frame's nodes streamed while the previous one is still being
// corrected, random output backpressure and s_axis_mesh gaps (seed printed). Oracle: the HLS
// model with each frame's spacing and nodes; the co-simulation runs the same case in
// VerilogCosim.MeshNodeCountChangeInFlight.
TEST(RtlGenerators, MeshNodeCountChangeBetweenFramesInFlight) {
  namespace gs = rtl::gen_switch;
  using Core = rtl::RtlCore<PixelMono8, hw::PrecisionOpenCV>;
  const gs::MeshCase mc = gs::mesh_case();
  for (std::uint32_t seed : {31u, 32u}) {
    std::printf("MeshNodeCountChangeBetweenFramesInFlight: seed %u\n", seed);
    const gs::Outcome<Core> o = gs::run_mesh<Core, PixelMono8>(mc, seed);
    const std::string e = gs::check_mesh<PixelMono8>(mc, o);
    EXPECT_TRUE(e.empty()) << "seed " << seed << ":\n" << e;
  }
}

// The same switch over random spacings and node grids (mesh_draw: spacing m + 1..3 subsampled at
// a random node offset, either mesh first), random output backpressure and node TVALID.
TEST(RtlGenerators, MeshNodeCountChangeOverRandomSpacings) {
  namespace gs = rtl::gen_switch;
  using Core = rtl::RtlCore<PixelMono8, hw::PrecisionOpenCV>;
  const int max_delta = hw::kMeshMaxLog2 - gs::mesh_case().a.mesh.log2_spacing;
  ASSERT_GE(max_delta, 1);
  for (std::uint32_t seed = 901; seed <= 916; ++seed) {
    const gs::MeshDraw d = gs::mesh_draw(seed, std::min(max_delta, 3));
    std::printf("MeshNodeCountChangeOverRandomSpacings: %s\n", d.what.c_str());
    const gs::MeshCase mc = gs::mesh_case(d.delta, d.oi, d.oj, d.swap);
    const gs::Outcome<Core> o = gs::run_mesh<Core, PixelMono8>(mc, seed);
    const std::string e = gs::check_mesh<PixelMono8>(mc, o);
    EXPECT_TRUE(e.empty()) << d.what << ":\n" << e;
  }
}

// ----- mesh stream
// --------------------------------------------------------------------------------

TEST(RtlGenerators, StarvedMeshStreamIsFlaggedCountedAndRecovers) {
  const fs::path dir = kVectors / "mono8_mesh_barrel_opencv";
  const LoadedCore core = load_core((dir / "core.json").string());
  const cv::Mat input = read_image((dir / "input.png").string());
  rtl::RtlRunOptions opt;
  opt.timing = rtl::parse_timing("96x72+40+10");
  opt.mesh_starve_from = 2000;    // inside frame 1, after the three preloaded node rows
  opt.mesh_starve_clocks = 6000;  // 44 line periods without a node
  opt.max_cycles = 200000;        // a deadlock fails the run
  const rtl::RtlRunResult r =
      expect_generator_bit_exact(core, {input, input}, PixelKind::kMono8, "starved mesh", opt);
  std::printf(
      "starved mesh: %llu underrun clocks, %llu node-wait clocks, %llu input stall "
      "clocks, %llu clocks total\n",
      static_cast<unsigned long long>(r.stats.mesh_underrun_cycles),
      static_cast<unsigned long long>(r.stats.mesh_node_wait_cycles),
      static_cast<unsigned long long>(r.stats.in_stall_cycles),
      static_cast<unsigned long long>(r.cycles));
  EXPECT_NE(r.flags & rtl::kStatusMeshUnderrun, 0u);
  EXPECT_GT(r.stats.mesh_underrun_cycles, 0u);
  EXPECT_LT(r.cycles, opt.max_cycles);

  // The same stream without the gap: no underrun.
  opt.mesh_starve_clocks = 0;
  const rtl::RtlRunResult ok =
      expect_generator_bit_exact(core, {input, input}, PixelKind::kMono8, "mesh", opt);
  EXPECT_EQ(ok.flags & rtl::kStatusMeshUnderrun, 0u);
  EXPECT_EQ(ok.stats.mesh_underrun_cycles, 0u);
}

}  // namespace
}  // namespace ldc

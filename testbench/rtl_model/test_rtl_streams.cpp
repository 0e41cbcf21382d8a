// SPDX-License-Identifier: Apache-2.0
// Broken input streams into the cycle model: early/late/missing TLAST, missing SOF, SOF mid-frame,
// missing and extra lines, frames of the wrong size, random corruption. Each case sets its
// documented status bit, completes the frame with the documented fill (checked bit-exactly
// against the HLS model run on the equivalent repaired image), resynchronizes at the next SOF
// and finishes within a bounded number of clocks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "host/hw/line_plan.h"
#include "host/hw/lut.h"
#include "host/sim/hls_model.h"
#include "rtl_model/rtl_config.h"
#include "rtl_model/rtl_core.h"
#include "rtl_model/rtl_drivers.h"
#include "rtl_model/rtl_runner.h"

namespace ldc {
namespace {

// testbench/rtl/test_verilog_streams.cpp compiles this file again with LDC_STREAM_CORE set to
// the Verilated RTL in lockstep with the model: every case and fuzz seed then also runs the RTL.
#ifdef LDC_STREAM_CORE
using Core8 = LDC_STREAM_CORE;
#else
using Core8 = rtl::RtlCore<PixelMono8, hw::PrecisionDefault>;
#endif
using Source = rtl::VideoSource<Core8>;

constexpr int kW = 64, kH = 48;
constexpr std::uint32_t kBorder = 99;
constexpr std::uint64_t kMaxClocks = 400000;  // every case finishes in well under this

cv::Mat test_image(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 255);
  cv::Mat img(kH, kW, CV_8UC1);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u)
      img.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>((u * 5 + v * 3 + d(rng) / 4) & 255);
  return img;
}

/// A gentle barrel map: every output row reads a few source rows, borders appear at the corners.
struct MapSetup {
  QuantizedLut lut;
  LinePlan plan;
  CoreRegisters regs;
  MapSetup() {
    DenseMap m(kW, kH);
    const double f = 50.0, cx = (kW - 1) / 2.0, cy = (kH - 1) / 2.0;
    for (int v = 0; v < kH; ++v)
      for (int u = 0; u < kW; ++u) {
        const double x = (u - cx) / f, y = (v - cy) / f, r2 = x * x + y * y;
        const double kr = 1 - 0.2 * r2;
        m.x[m.index(u, v)] = cx + 1.1 * f * x * kr;
        m.y[m.index(u, v)] = cy + 1.1 * f * y * kr;
      }
    lut = quantize_map(m, Preset::kDefault, kW, kH);
    plan = plan_line_buffer(lut, kW, kH);
    regs = CoreRegisters{plan.line_rows, plan.latency_rows, kBorder};
  }
};

/// The model, driven with 64x48 frames in a 80 x 52 raster (16 blank clocks, 4 blank lines).
class StreamRig {
 public:
  explicit StreamRig(int frames_of_lut = 8, const rtl::ReadyPattern& ready = rtl::ReadyPattern())
      : h_(rtl::RtlParams(), rtl::parse_timing("64x48+16+4"), kW, kH, ready) {
    h_.reset();
    h_.lut.load(lut_words(setup_.lut), frames_of_lut);
    h_.configure(
        rtl::RegisterSet{kW, kH, kW, kH, setup_.regs.line_rows, setup_.regs.latency_rows, kBorder});
  }
  /// Queues `img` (any size: its size is what the source sends) with optional line lengths and
  /// beat edits.
  void send(const cv::Mat& img, std::vector<int> line_beats = {}, Source::Edit edit = nullptr) {
    Source::Frame f;
    f.width = img.cols;
    f.height = img.rows;
    f.pixels.assign(img.data, img.data + img.total());
    f.line_beats = std::move(line_beats);
    f.edit = std::move(edit);
    h_.video.add_frame(std::move(f));
  }
  /// Runs to idle; fails the test if that takes more than kMaxClocks (a deadlock). Then reads
  /// STATUS and every counter and evidence register over AXI4-Lite: with a lockstep core (the
  /// Verilog build of this file) RDATA is compared on each read, so the RTL's flags and counts
  /// after every broken stream are checked against the model's, not only its ports. The reads
  /// come after `clocks()` is taken; stats() and flags() are the model's, unchanged by a read.
  void run() {
    const std::uint64_t start = h_.core.cycle();
    ASSERT_TRUE(h_.run_until_idle(kMaxClocks)) << "no progress after " << kMaxClocks << " clocks";
    clocks_ = h_.core.cycle() - start;
    read_back();
  }
  /// STATUS, every counter and evidence register, read over AXI4-Lite (see run()).
  void read_back() {
    h_.read_reg(rtl::kRegStatus);
    for (std::uint32_t a = rtl::kRegScheduleViolations; a <= rtl::kRegGenLatency; a += 4)
      h_.read_reg(a);
  }
  std::uint32_t flags() const { return h_.core.status_flags(); }
  rtl::RtlStats stats() const { return h_.core.stats(); }
  std::size_t frames_out() const { return h_.sink.complete_frames(); }
  std::size_t framing_errors() const { return h_.sink.framing_errors(); }
  cv::Mat frame(std::size_t i) const {
    cv::Mat m(kH, kW, CV_8UC1);
    const auto& f = h_.sink.frames().at(i);
    std::copy(f.begin(), f.end(), m.data);
    return m;
  }
  /// The HLS model's output for `src` (a well-formed kW x kH image).
  cv::Mat hls(const cv::Mat& src) const {
    return run_hls_model(src, PixelKind::kMono8, setup_.lut, setup_.regs).image;
  }
  rtl::Harness<Core8>& harness() { return h_; }
  std::uint64_t clocks() const { return clocks_; }

 private:
  MapSetup setup_;
  rtl::Harness<Core8> h_;
  std::uint64_t clocks_ = 0;
};

int differing(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::countNonZero(d);
}

/// `img` with rows [row0, kH) from column col0 on (row0 only) and all later rows set to border.
cv::Mat filled_from(const cv::Mat& img, int row0, int col0) {
  cv::Mat out = img.clone();
  for (int v = row0; v < kH; ++v)
    for (int u = (v == row0 ? col0 : 0); u < kW; ++u) out.at<std::uint8_t>(v, u) = kBorder;
  return out;
}

constexpr std::uint32_t kStreamBits = hw::kStatusSofMissing | hw::kStatusSofUnexpected |
                                      hw::kStatusEolEarly | hw::kStatusEolMissing |
                                      rtl::kStatusLinesMissing | rtl::kStatusLinesExtra;

// ----- the reference: well-formed frames ---------------------------------------------------------

TEST(RtlStream, WellFormedFramesHaveNoStreamErrors) {
  StreamRig rig;
  const cv::Mat a = test_image(1), b = test_image(2);
  rig.send(a);
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits, 0u) << rtl::status_names(rig.flags());
  ASSERT_EQ(rig.frames_out(), 2u);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(a)), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);
  EXPECT_EQ(rig.stats().stream_errors, 0u);
  EXPECT_EQ(rig.stats().dropped_beats, 0u);
}

// ----- line errors
// ---------------------------------------------------------------------------------

TEST(RtlStream, EarlyTlastPadsTheLineWithTheBorder) {
  StreamRig rig;
  const cv::Mat a = test_image(3), b = test_image(4);
  std::vector<int> beats(kH, kW);
  beats[5] = 20;  // line 5 ends after 20 pixels (TLAST on the 20th)
  rig.send(a, beats);
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits, std::uint32_t{hw::kStatusEolEarly});
  EXPECT_EQ(rig.stats().stream_errors, 1u);
  ASSERT_EQ(rig.frames_out(), 2u);
  cv::Mat want = a.clone();
  for (int u = 20; u < kW; ++u) want.at<std::uint8_t>(5, u) = kBorder;
  EXPECT_EQ(differing(rig.frame(0), rig.hls(want)), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);  // the next frame is clean
  EXPECT_EQ(rig.stats().in_pixels, 2u * kW * kH - 44u);
}

TEST(RtlStream, LateTlastDropsTheExtraPixels) {
  StreamRig rig;
  const cv::Mat a = test_image(5), b = test_image(6);
  std::vector<int> beats(kH, kW);
  beats[7] = kW + 6;  // TLAST six pixels late
  rig.send(a, beats);
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits, std::uint32_t{hw::kStatusEolMissing});
  EXPECT_EQ(rig.stats().dropped_beats, 6u);
  ASSERT_EQ(rig.frames_out(), 2u);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(a)), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);
}

TEST(RtlStream, MissingTlastSwallowsTheNextLineAndTheFrameIsFilled) {
  StreamRig rig;
  const cv::Mat a = test_image(7), b = test_image(8);
  // No TLAST at the end of line 3: the line ends at in_width, beats are dropped up to the next
  // TLAST (all of line 4), so the frame receives 47 lines; the next SOF fills row 47.
  rig.send(a, {}, [](int line, int col, Source::Beat& beat) {
    if (line == 3 && col == kW - 1) beat.last = false;
    return true;
  });
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits,
            std::uint32_t{hw::kStatusEolMissing | rtl::kStatusLinesMissing});
  EXPECT_EQ(rig.stats().dropped_beats, static_cast<std::uint64_t>(kW));
  ASSERT_EQ(rig.frames_out(), 2u);
  cv::Mat want = a.clone();
  for (int v = 4; v < kH - 1; ++v) a.row(v + 1).copyTo(want.row(v));
  want.row(kH - 1).setTo(kBorder);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(want)), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);
}

// ----- frame errors
// ---------------------------------------------------------------------------------

TEST(RtlStream, MissingSofDropsThatFrameAndResyncsAtTheNext) {
  StreamRig rig;
  const cv::Mat a = test_image(9), b = test_image(10), c = test_image(11);
  rig.send(a);
  rig.send(b, {}, [](int line, int col, Source::Beat& beat) {
    if (line == 0 && col == 0) beat.user = false;
    return true;
  });
  rig.send(c);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits, std::uint32_t{hw::kStatusSofMissing});
  EXPECT_EQ(rig.stats().dropped_beats, static_cast<std::uint64_t>(kW * kH));
  ASSERT_EQ(rig.frames_out(), 2u);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(a)), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(c)), 0);
}

TEST(RtlStream, SofMidLineCutsTheFrameFillsItAndStartsTheNext) {
  StreamRig rig;
  const cv::Mat a = test_image(12), b = test_image(13);
  // The source abandons frame a in line 20 after 30 pixels (no TLAST) and starts frame b.
  std::vector<int> beats(21, kW);
  beats[20] = 30;
  rig.send(a.rowRange(0, 21).clone(), beats, [](int line, int col, Source::Beat& beat) {
    if (line == 20 && col == 29) beat.last = false;
    return true;
  });
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits,
            std::uint32_t{hw::kStatusSofUnexpected | rtl::kStatusLinesMissing});
  ASSERT_EQ(rig.frames_out(), 2u);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(filled_from(a, 20, 30))), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);
  EXPECT_EQ(rig.framing_errors(), 0u);
}

TEST(RtlStream, MissingLinesAreFilledWithTheBorder) {
  StreamRig rig;
  const cv::Mat a = test_image(14), b = test_image(15);
  rig.send(a.rowRange(0, 40).clone());  // 40 of 48 lines, then the next SOF
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits, std::uint32_t{rtl::kStatusLinesMissing});
  ASSERT_EQ(rig.frames_out(), 2u);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(filled_from(a, 40, 0))), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);
}

TEST(RtlStream, ExtraLinesAreDropped) {
  StreamRig rig;
  const cv::Mat a = test_image(16), b = test_image(17);
  cv::Mat tall(kH + 3, kW, CV_8UC1);
  a.copyTo(tall.rowRange(0, kH));
  tall.rowRange(kH, kH + 3).setTo(7);
  rig.send(tall);
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits, std::uint32_t{rtl::kStatusLinesExtra});
  EXPECT_EQ(rig.stats().dropped_beats, 3u * kW);
  ASSERT_EQ(rig.frames_out(), 2u);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(a)), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);
}

TEST(RtlStream, SmallerFrameIsPaddedAndFilled) {
  StreamRig rig;
  const cv::Mat a = test_image(18), b = test_image(19);
  rig.send(a(cv::Rect(0, 0, kW - 4, kH - 4)).clone());  // 60 x 44
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits,
            std::uint32_t{hw::kStatusEolEarly | rtl::kStatusLinesMissing});
  EXPECT_EQ(rig.stats().stream_errors, static_cast<std::uint64_t>(kH - 4 + 1));
  ASSERT_EQ(rig.frames_out(), 2u);
  cv::Mat want = filled_from(a, kH - 4, 0);
  want(cv::Rect(kW - 4, 0, 4, kH)).setTo(kBorder);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(want)), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);
}

TEST(RtlStream, LargerFrameIsCropped) {
  StreamRig rig;
  const cv::Mat a = test_image(20), b = test_image(21);
  cv::Mat big(kH + 4, kW + 6, CV_8UC1, cv::Scalar::all(3));
  a.copyTo(big(cv::Rect(0, 0, kW, kH)));
  rig.send(big);  // 70 x 52
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits,
            std::uint32_t{hw::kStatusEolMissing | rtl::kStatusLinesExtra});
  EXPECT_EQ(rig.stats().dropped_beats, static_cast<std::uint64_t>(kH * 6 + 4 * (kW + 6)));
  ASSERT_EQ(rig.frames_out(), 2u);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(a)), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);
}

TEST(RtlStream, StreamThatStopsMidFrameCompletesWhenTheNextSofArrives) {
  StreamRig rig;
  const cv::Mat a = test_image(22), b = test_image(23);
  rig.send(a.rowRange(0, 10).clone());
  // Then nothing for four frame times (every beat of four frames dropped), then a clean frame.
  for (int k = 0; k < 4; ++k)
    rig.send(cv::Mat(1, kW, CV_8UC1, cv::Scalar::all(0)), {},
             [](int, int, Source::Beat&) { return false; });
  rig.send(b);
  rig.run();
  EXPECT_EQ(rig.flags() & kStreamBits, std::uint32_t{rtl::kStatusLinesMissing});
  ASSERT_EQ(rig.frames_out(), 2u);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(filled_from(a, 10, 0))), 0);
  EXPECT_EQ(differing(rig.frame(1), rig.hls(b)), 0);
}

TEST(RtlStream, ConfigErrorFrameIsDroppedAndAFixedConfigRecovers) {
  StreamRig rig;
  rtl::Harness<Core8>& h = rig.harness();
  h.write_reg(rtl::kRegLineRows, 1);  // N = 1 < 2: invalid
  h.write_reg(rtl::kRegControl, rtl::kControlEnable | rtl::kControlCommit);
  const cv::Mat a = test_image(24), b = test_image(25);
  rig.send(a);
  while (h.core.stats().dropped_beats == 0) h.step();
  EXPECT_NE(rig.flags() & hw::kStatusConfigError, 0u);
  MapSetup s;
  h.write_reg(rtl::kRegLineRows, static_cast<std::uint32_t>(s.regs.line_rows));
  h.write_reg(rtl::kRegControl, rtl::kControlEnable | rtl::kControlCommit);
  rig.send(b);
  rig.run();
  ASSERT_EQ(rig.frames_out(), 1u);
  EXPECT_EQ(differing(rig.frame(0), rig.hls(b)), 0);
  EXPECT_EQ(rig.stats().dropped_beats, static_cast<std::uint64_t>(kW * kH));
  EXPECT_EQ(rig.flags() & kStreamBits, 0u) << rtl::status_names(rig.flags());
}

// ----- random corruption
// ------------------------------------------------------------------------------

TEST(RtlStream, RandomCorruptionNeverDeadlocksAndResynchronizes) {
  const std::uint32_t seed0 = 4242u;
  for (std::uint32_t seed = seed0; seed < seed0 + 6u; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    StreamRig rig(64);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> rows(kH - 6, kH + 6), cols(kW - 8, kW + 8), pick(0, 999);
    for (int k = 0; k < 4; ++k) {
      const cv::Mat img = test_image(seed * 10u + static_cast<std::uint32_t>(k));
      cv::Mat sent(rows(rng), kW + 8, CV_8UC1, cv::Scalar::all(1));
      img.rowRange(0, std::min(kH, sent.rows))
          .copyTo(sent(cv::Rect(0, 0, kW, std::min(kH, sent.rows))));
      std::vector<int> beats(static_cast<std::size_t>(sent.rows), kW);
      for (int& b : beats)
        if (pick(rng) < 80) b = cols(rng);
      const std::uint32_t edit_seed = static_cast<std::uint32_t>(rng());
      auto edit_rng = std::make_shared<std::mt19937>(edit_seed);
      rig.send(sent, beats, [edit_rng](int, int, Source::Beat& beat) {
        const int r = std::uniform_int_distribution<int>(0, 9999)(*edit_rng);
        if (r < 3)
          beat.user = !beat.user;
        else if (r < 6)
          beat.last = !beat.last;
        return r >= 9990 ? false : true;
      });
    }
    const cv::Mat clean = test_image(seed);
    rig.send(clean);
    rig.run();
    std::printf(
        "seed %u: %zu frames out, %llu stream errors, %llu dropped beats, %llu clocks, %s\n", seed,
        rig.frames_out(), static_cast<unsigned long long>(rig.stats().stream_errors),
        static_cast<unsigned long long>(rig.stats().dropped_beats),
        static_cast<unsigned long long>(rig.clocks()), rtl::status_names(rig.flags()).c_str());
    // Every output frame is well-formed, every started frame came out, the last one is exact.
    EXPECT_EQ(rig.framing_errors(), 0u);
    EXPECT_EQ(rig.stats().frames_out, rig.stats().frames_in);
    ASSERT_GE(rig.frames_out(), 1u);
    EXPECT_EQ(differing(rig.frame(rig.frames_out() - 1), rig.hls(clean)), 0);
    EXPECT_NE(rig.flags() & kStreamBits, 0u);
    EXPECT_LT(rig.clocks(), kMaxClocks);
  }
}

// ----- stream-fault fuzzing
// ---------------------------------------------------------------------------
// Each seed builds a random sequence of frames, each either clean or carrying a random mixture
// of fault classes, with random gaps in TVALID and a random output TREADY. Invariants (oracle:
// the documented framing rules in docs/rtl-model.md, and the HLS model for every clean frame):
// the model goes idle within a clock bound (no deadlock); every output frame is complete and
// well-framed (kW x kH beats, TUSER first, TLAST at each line end) and their number is the one
// the framing rules give; every injected fault class sets its status bit and no stream bit is
// set that the injected classes cannot explain; and every clean frame, which always follows the
// faulty ones (resynchronisation at its SOF), is bit-exact with the HLS model.

enum FaultClass : unsigned {
  kFaultEarlyTlast = 1u << 0,    ///< a line with TLAST 1..8 beats early
  kFaultLateTlast = 1u << 1,     ///< a line with TLAST 1..6 beats late (extra beats in the line)
  kFaultMissingTlast = 1u << 2,  ///< no TLAST on a line's last beat
  kFaultMissingTuser = 1u << 3,  ///< no TUSER on the frame's first beat (the whole frame)
  kFaultExtraTuser = 1u << 4,    ///< TUSER on a beat inside the frame
  kFaultDroppedBeat = 1u << 5,   ///< one beat inside a line never sent
  kFaultExtraLines = 1u << 6,    ///< 2..4 lines after the last one
  kFaultMissingLines = 1u << 7,  ///< the frame ends 1..8 lines early
};
constexpr unsigned kFaultClasses = 8;
const char* const kFaultNames[kFaultClasses] = {"early-TLAST",   "late-TLAST",   "missing-TLAST",
                                                "missing-TUSER", "extra-TUSER",  "dropped-beat",
                                                "extra-lines",   "missing-lines"};

std::string fault_names(unsigned faults) {
  std::string out;
  for (unsigned i = 0; i < kFaultClasses; ++i)
    if (faults & (1u << i)) out += (out.empty() ? "" : "+") + std::string(kFaultNames[i]);
  return out.empty() ? "clean" : out;
}

/// The status bit each class must set, and the stream bits it may set besides (a missing TLAST
/// swallows the next line, so the frame is a line short; the part of a frame after an extra
/// TUSER is a frame of its own, short and possibly starting mid-line).
std::uint32_t required_bit(unsigned fault) {
  switch (fault) {
    case kFaultEarlyTlast:
    case kFaultDroppedBeat:
      return hw::kStatusEolEarly;
    case kFaultLateTlast:
    case kFaultMissingTlast:
      return hw::kStatusEolMissing;
    case kFaultMissingTuser:
      return hw::kStatusSofMissing;
    case kFaultExtraTuser:
      return hw::kStatusSofUnexpected;
    case kFaultExtraLines:
      return rtl::kStatusLinesExtra;
    default:
      return rtl::kStatusLinesMissing;
  }
}
std::uint32_t allowed_bits(unsigned fault) {
  switch (fault) {
    case kFaultMissingTlast:
      return hw::kStatusEolMissing | rtl::kStatusLinesMissing;
    case kFaultExtraTuser:
      return hw::kStatusSofUnexpected | hw::kStatusEolEarly | rtl::kStatusLinesMissing |
             rtl::kStatusLinesExtra;
    default:
      return required_bit(fault);
  }
}

/// One frame of a fault sequence: what the source sends.
struct FaultyFrame {
  cv::Mat sent;  ///< height = lines sent, width kW
  std::vector<int> line_beats;
  Source::Edit edit;
  unsigned faults = 0;
  int outputs = 1;  ///< output frames it produces (0: dropped, 2: cut in two by an extra TUSER)
  bool tuser_at_line_start = false;  ///< the extra TUSER is on a line's first beat
};

/// A random mixture of fault classes on `img`. `may_drop_sof`: the previous frame ended with
/// exactly kH lines, so a frame without SOF is seen as one (otherwise its lines would complete
/// the previous frame, a different and separately tested case).
FaultyFrame make_faulty(const cv::Mat& img, std::mt19937& rng, bool may_drop_sof) {
  auto chance = [&rng](int percent) {
    return std::uniform_int_distribution<int>(0, 99)(rng) < percent;
  };
  auto between = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  FaultyFrame f;
  if (may_drop_sof && chance(15)) {
    f.faults = kFaultMissingTuser;
  } else {
    do {
      f.faults = 0;
      for (unsigned i = 0; i < kFaultClasses; ++i)
        if (i != 3 && chance(30)) f.faults |= 1u << i;
    } while (f.faults == 0);
    if ((f.faults & kFaultExtraLines) && (f.faults & kFaultMissingLines))
      f.faults &= chance(50) ? ~kFaultExtraLines : ~kFaultMissingLines;
  }
  int height = kH;
  if (f.faults & kFaultMissingLines) height = kH - between(1, 8);
  if (f.faults & kFaultExtraLines) height = kH + between(2, 4);
  f.sent = cv::Mat(height, kW, CV_8UC1, cv::Scalar::all(7));
  img.rowRange(0, std::min(kH, height)).copyTo(f.sent.rowRange(0, std::min(kH, height)));
  f.line_beats.assign(static_cast<std::size_t>(height), kW);
  // Line faults on distinct lines 1, 4, 7, ... (a missing TLAST swallows the line after it, which
  // therefore carries no fault of its own), all before the last line the frame surely has.
  std::vector<int> lines;
  for (int l = 1; l < std::min(kH, height) - 6; l += 3) lines.push_back(l);
  std::shuffle(lines.begin(), lines.end(), rng);
  std::size_t next_line = 0;
  int last_fault_line = 0;
  auto take_line = [&] {
    const int l = lines.at(next_line++);
    last_fault_line = std::max(last_fault_line, l);
    return l;
  };
  int missing_tlast = -1, dropped_line = -1, dropped_col = -1, tuser_line = -1, tuser_col = -1;
  if (f.faults & kFaultEarlyTlast)
    f.line_beats[static_cast<std::size_t>(take_line())] = kW - between(1, 8);
  if (f.faults & kFaultLateTlast)
    f.line_beats[static_cast<std::size_t>(take_line())] = kW + between(1, 6);
  if (f.faults & kFaultMissingTlast) missing_tlast = take_line();
  if (f.faults & kFaultDroppedBeat) {
    dropped_line = take_line();
    dropped_col = between(1, kW - 2);
  }
  if (f.faults & kFaultExtraTuser) {
    // After every other fault, so each of those is seen by the frame it was injected in.
    tuser_line = between(last_fault_line + 2, std::min(kH, height) - 3);
    tuser_col = between(0, 3) == 0 ? 0 : between(1, kW - 1);
    f.tuser_at_line_start = tuser_col == 0;
    f.outputs = 2;
  }
  const bool drop_sof = (f.faults & kFaultMissingTuser) != 0;
  if (drop_sof) f.outputs = 0;
  f.edit = [=](int line, int col, Source::Beat& beat) {
    if (drop_sof && line == 0 && col == 0) beat.user = false;
    if (line == missing_tlast && col == kW - 1) beat.last = false;
    if (line == tuser_line && col == tuser_col) beat.user = true;
    return !(line == dropped_line && col == dropped_col);
  };
  return f;
}

/// Frame faults that leave exactly kH lines in the frame (the next frame may then lose its SOF).
bool ends_with_full_frame(unsigned faults) {
  return (faults &
          (kFaultMissingTlast | kFaultExtraTuser | kFaultExtraLines | kFaultMissingLines)) == 0;
}

/// One seed: builds and runs the sequence, then checks every invariant (gtest failures).
void run_fault_seed(std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto between = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  rtl::ReadyPattern ready;
  if (between(0, 2) != 0) {
    ready.kind = rtl::ReadyPattern::kRandom;
    ready.probability = 0.6 + 0.1 * between(0, 4);
    ready.seed = static_cast<std::uint32_t>(rng());
  }
  StreamRig rig(64, ready);
  const double gap = 0.05 * between(0, 4);
  rig.harness().video.set_gap_probability(gap, static_cast<std::uint32_t>(rng()));
  struct Expect {
    cv::Mat clean;  ///< empty for a faulty frame
    int outputs;
  };
  std::vector<Expect> expect;
  std::uint32_t allowed = 0;
  unsigned injected = 0;  // classes whose status bit must show
  std::string plan;
  bool full = true;  // the previous frame ended with exactly kH lines
  const int frames = between(2, 5);
  for (int k = 0; k < frames; ++k) {
    const cv::Mat img = test_image(seed * 16u + static_cast<std::uint32_t>(k));
    if (between(0, 3) == 0) {
      rig.send(img);
      expect.push_back({img, 1});
      plan += " clean";
      full = true;
      continue;
    }
    FaultyFrame f = make_faulty(img, rng, full);
    // An extra TUSER ends the frame early, so that frame's line count is not what the source
    // sent: its extra or missing lines are not required to show.
    const unsigned line_count = kFaultExtraLines | kFaultMissingLines;
    const unsigned masked = (f.faults & kFaultExtraTuser) ? line_count : 0u;
    for (unsigned i = 0; i < kFaultClasses; ++i)
      if (f.faults & (1u << i)) allowed |= allowed_bits(1u << i);
    injected |= f.faults & ~masked;
    // An SOF on a line's first beat cuts no line: the frame it ends is one with missing lines
    // (kStatusLinesMissing; kStatusSofUnexpected only when it cuts a line, rtl_config.h).
    if (f.tuser_at_line_start) {
      injected &= ~static_cast<unsigned>(kFaultExtraTuser);
      injected |= kFaultMissingLines;
    }
    plan += " " + fault_names(f.faults);
    full = ends_with_full_frame(f.faults);
    expect.push_back({cv::Mat(), f.outputs});
    rig.send(f.sent, f.line_beats, f.edit);
  }
  const cv::Mat last = test_image(seed * 16u + 15u);
  rig.send(last);
  expect.push_back({last, 1});
  std::printf("stream-fault seed %u: ready %s, TVALID gaps %.2f, frames%s clean\n", seed,
              rtl::ready_pattern_name(ready).c_str(), gap, plan.c_str());
  std::fflush(stdout);

  // Clock bound: each frame takes at most a frame period plus its extra beats, stretched by the
  // output duty and the input gaps; 8x that covers the flush and start-up.
  const double stretch = 1.0 / (ready.duty() * (1.0 - gap));
  const auto bound =
      static_cast<std::uint64_t>(8.0 * stretch * 80.0 * 56.0 * static_cast<double>(expect.size()));
  const std::uint64_t start = rig.harness().core.cycle();
  ASSERT_TRUE(rig.harness().run_until_idle(bound))
      << "seed " << seed << ": deadlock, not idle after " << bound << " clocks";
  const std::uint32_t flags = rig.flags() & kStreamBits;
  std::printf("  -> %zu frames out in %llu clocks, %s\n", rig.frames_out(),
              static_cast<unsigned long long>(rig.harness().core.cycle() - start),
              rtl::status_names(flags).c_str());
  rig.read_back();  // the Verilog build compares the RTL's registers here

  EXPECT_EQ(rig.framing_errors(), 0u) << "seed " << seed;
  int outputs = 0;
  for (const Expect& e : expect) outputs += e.outputs;
  ASSERT_EQ(rig.frames_out(), static_cast<std::size_t>(outputs)) << "seed " << seed;
  EXPECT_EQ(rig.harness().sink.frames().size(), static_cast<std::size_t>(outputs));
  EXPECT_EQ(rig.stats().frames_out, rig.stats().frames_in) << "seed " << seed;
  for (unsigned i = 0; i < kFaultClasses; ++i) {
    if (injected & (1u << i)) {
      EXPECT_NE(flags & required_bit(1u << i), 0u)
          << "seed " << seed << ": " << kFaultNames[i] << " did not set its status bit; flags "
          << rtl::status_names(flags);
    }
  }
  EXPECT_EQ(flags & ~allowed, 0u) << "seed " << seed << ": unexplained status bits "
                                  << rtl::status_names(flags & ~allowed);
  std::size_t out = 0;
  for (std::size_t k = 0; k < expect.size(); ++k) {
    if (!expect[k].clean.empty()) {
      const cv::Mat want = rig.hls(expect[k].clean);
      const cv::Mat got = rig.frame(out);
      const int diff = differing(got, want);
      EXPECT_EQ(diff, 0) << "seed " << seed << ": clean frame " << k << " (output " << out
                         << ") differs from the HLS model in " << diff << " pixels";
      for (int v = 0, shown = 0; v < kH && diff && shown < 5; ++v)
        for (int u = 0; u < kW && shown < 5; ++u)
          if (got.at<std::uint8_t>(v, u) != want.at<std::uint8_t>(v, u)) {
            ++shown;
            ADD_FAILURE() << "  (" << u << "," << v << "): got " << int(got.at<std::uint8_t>(v, u))
                          << ", HLS " << int(want.at<std::uint8_t>(v, u));
          }
    }
    out += static_cast<std::size_t>(expect[k].outputs);
  }
}

/// Seeds: LDC_STREAM_FUZZ_SEEDS (count) and LDC_STREAM_FUZZ_SEED0 (first) for a longer run
/// (scripts/fuzz --streams N); the fixed set below otherwise.
std::uint32_t env_or(const char* name, std::uint32_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? static_cast<std::uint32_t>(std::strtoul(v, nullptr, 10)) : fallback;
}

TEST(RtlStreamFuzz, RandomFaultMixturesKeepTheInvariants) {
  const std::uint32_t seed0 = env_or("LDC_STREAM_FUZZ_SEED0", 1000u);
  const std::uint32_t seeds = env_or("LDC_STREAM_FUZZ_SEEDS", 24u);
  for (std::uint32_t seed = seed0; seed < seed0 + seeds; ++seed) {
    SCOPED_TRACE("stream-fault seed " + std::to_string(seed) + " (rerun: LDC_STREAM_FUZZ_SEED0=" +
                 std::to_string(seed) + " LDC_STREAM_FUZZ_SEEDS=1)");
    run_fault_seed(seed);
    if (HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace ldc

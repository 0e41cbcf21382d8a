// SPDX-License-Identifier: Apache-2.0
// The tone closed loop (host/flows/tone_loop.h) on the tunnel sequence. Derived bound: Cho's
// operator is memoryless and the table of frame k+1 comes from frame k's statistics (one frame
// of latency through the double buffer), so once the exposure is constant again (every frame
// after the exit step) frame k's output must equal exactly the curve of its own statistics
// applied to it: the loop recovers at the first frame after the exit. The expectation is
// computed independently here (host luma_stats + cho_tone_curve + apply_tone_curve on the fast
// engine's corrected frame), not read from the loop.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "host/analysis/niq.h"
#include "host/flows/generate.h"
#include "host/flows/tone_loop.h"
#include "host/sim/fast_engine.h"
#include "host/util/file_util.h"
#include "host/util/image_io.h"

namespace ldc {
namespace {

TEST(ToneLoop, TunnelExitRecoveredOneFrameAfterTheStep) {
  const int w = 96, h = 72;
  LensModel lens;
  lens.kind = LensKind::kBrown;
  lens.image_width = w;
  lens.image_height = h;
  lens.camera = {80.0, 80.0, 47.5, 35.5};
  lens.brown[0] = -0.25;
  GenerateRequest req;
  req.lens_model = lens;
  req.pixel = PixelKind::kMono8;
  GeneratedCore gen = build_core(req);
  const std::string dir = std::string(LDC_BINARY_DIR) + "/test_tone_loop";
  make_directories(dir);
  write_core(gen, dir);
  const unsigned seed = 4242;
  std::printf("base image seed %u\n", seed);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 60);
  cv::Mat base(h, w, CV_8UC1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      base.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(40 + (u + v) + d(rng));
  write_image(dir + "/base.png", base);

  ToneLoopOptions opt;
  opt.config = dir + "/core.json";
  opt.sequence = "tunnel";
  opt.input = dir + "/base.png";
  opt.frames = 9;
  const ToneLoopResult res = run_tone_loop(opt);
  std::printf("%s", res.summary.c_str());
  ASSERT_EQ(res.frames.size(), 9u);

  const LoadedCore core = load_core(opt.config);
  FastEngine engine(PixelKind::kMono8, core.lut, core.src_width, core.src_height, core.regs,
                    FastOptions{});
  for (int k = 0; k < 9; ++k) {
    const cv::Mat corrected = engine.run(tunnel_frame(base, 8, k));
    const LumaStats in = luma_stats(corrected, 8);
    const ToneCurve own = cho_tone_curve(in.histogram, 8, 8);
    const LumaStats out = luma_stats(apply_tone_curve(corrected, own), 8);
    const ToneLoopFrame& f = res.frames[static_cast<std::size_t>(k)];
    EXPECT_DOUBLE_EQ(f.nld_in, nld(in)) << "frame " << k << ": statistics registers";
    if (k == 0) continue;  // frame 0 runs with the plain rescale
    if (k == kTunnelExitFrame) {
      // The exit (a property of this data, the reason for the loop): the tunnel's curve clips the
      // daylight frame, its block contrast collapses to under half its own curve's.
      EXPECT_LT(f.ncd8_out, 0.5 * ncd(out, 8)) << "frame " << k;
    } else {
      // The derived bound: exactly the frame's own curve from the first frame after the exit.
      EXPECT_DOUBLE_EQ(f.nld_out, nld(out)) << "frame " << k << ": not recovered";
      EXPECT_DOUBLE_EQ(f.ncd8_out, ncd(out, 8)) << "frame " << k << ": not recovered";
    }
    // Frame 0's curve held (open loop) stays clipped after the exit.
    if (k > kTunnelExitFrame) {
      EXPECT_LT(f.ncd8_held, 0.5 * ncd(out, 8)) << "frame " << k;
    }
  }
}

}  // namespace
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Speed of the cycle-level model: one 1920x1080 mono8 frame of a barrel map (N ~ 240 rows), with
// 1080p60 timing (2200 x 1125 clocks) and back to back. Reports Mpixel/s (output pixels).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "host/hw/line_plan.h"
#include "host/hw/lut.h"
#include "rtl_model/rtl_runner.h"
#include "rtl_model/rtl_timing.h"

namespace {

struct Frame1080 {
  ldc::QuantizedLut lut;
  ldc::LinePlan plan;
  cv::Mat src;
  Frame1080() {
    const int w = 1920, h = 1080;
    // fx = fy = 1000, centre (959.5, 539.5), k1 = -0.3, k2 = 0.1 (test_lut_core's radial_map).
    ldc::DenseMap m(w, h);
    const double f = 1000.0, cx = 959.5, cy = 539.5;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const double x = (u - cx) / f, y = (v - cy) / f, r2 = x * x + y * y;
        const double kr = 1 - 0.3 * r2 + 0.1 * r2 * r2;
        m.x[m.index(u, v)] = cx + f * x * kr;
        m.y[m.index(u, v)] = cy + f * y * kr;
      }
    lut = ldc::quantize_map(m, ldc::Preset::kDefault, w, h);
    plan = ldc::plan_line_buffer(lut, w, h);
    src = cv::Mat(h, w, CV_8UC1);
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u)
        src.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>((u * 7 + v * 13) & 255);
  }
};

const Frame1080& frame() {
  static const Frame1080 f;
  return f;
}

void run(benchmark::State& state, const ldc::rtl::VideoTiming& timing) {
  const Frame1080& f = frame();
  const ldc::CoreRegisters regs{f.plan.line_rows, f.plan.latency_rows, 0u};
  ldc::rtl::RtlRunOptions opt;
  opt.timing = timing;
  std::uint64_t cycles = 0;
  for (auto _ : state) {
    const ldc::rtl::RtlRunResult r =
        ldc::rtl::run_rtl({f.src}, ldc::PixelKind::kMono8, f.lut, regs, opt);
    if (!r.finished || r.frames.size() != 1) state.SkipWithError("the model did not finish");
    cycles = r.cycles;
    benchmark::DoNotOptimize(r.frames.data());
  }
  const double pixels = static_cast<double>(f.lut.width) * f.lut.height;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(pixels));
  state.counters["Mpixel/s"] =
      benchmark::Counter(pixels * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["Mclock/s"] = benchmark::Counter(static_cast<double>(cycles) * 1e-6,
                                                  benchmark::Counter::kIsIterationInvariantRate);
  state.counters["N"] = f.plan.line_rows;
  state.counters["L"] = f.plan.latency_rows;
}

void BM_RtlModel1080p60Frame(benchmark::State& state) {
  run(state, ldc::rtl::parse_timing("1080p60"));
}
void BM_RtlModel1080BackToBack(benchmark::State& state) {
  run(state, ldc::rtl::back_to_back_timing());
}

BENCHMARK(BM_RtlModel1080p60Frame)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RtlModel1080BackToBack)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();

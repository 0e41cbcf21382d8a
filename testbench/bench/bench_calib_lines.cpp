// SPDX-License-Identifier: Apache-2.0
// Timing of the single-image line-grid calibration (Cho's method) on line_pattern_01 and a rendered
// grid.
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>
#include <string>

#include "calib/lines_calibrator.h"
#include "calib/target_renderer.h"

namespace {

const std::string kImage = LDC_SOURCE_DIR "/../shared/data/discorpy/line_pattern_01.jpg";

// The decoded image is cached: the calibration alone is timed.
const cv::Mat& line_pattern_01() {
  static const cv::Mat img = cv::imread(kImage, cv::IMREAD_GRAYSCALE);
  return img;
}

void report(benchmark::State& state, const ldc::LinesCalibration& c) {
  state.counters["points"] =
      static_cast<double>(c.after.horizontal.all.count + c.after.vertical.all.count);
  state.counters["evaluations"] = c.fit.evaluations;
  state.counters["hor_max"] = c.after.horizontal.all.max;
  state.counters["hor_mean"] = c.after.horizontal.all.mean;
  state.counters["ver_max"] = c.after.vertical.all.max;
  state.counters["ver_mean"] = c.after.vertical.all.mean;
  state.counters["extract_ms"] = c.timing.extract;
  state.counters["fit_ms"] = c.timing.fit;
}

void calibrate(benchmark::State& state, const cv::Mat& img,
               const ldc::LinesCalibrationOptions& opt) {
  if (img.empty()) {
    state.SkipWithError(("sample image absent: " + kImage).c_str());
    return;
  }
  ldc::LinesCalibration c;
  for (auto _ : state) {
    c = ldc::calibrate_lines(img, opt, "bench");
    benchmark::DoNotOptimize(c.lens.radial.data());
  }
  report(state, c);
}

void BM_CalibrateLinePattern01(benchmark::State& state) {
  calibrate(state, line_pattern_01(), {});
}

void BM_CalibrateLinePattern01Parallel(benchmark::State& state) {
  ldc::LinesCalibrationOptions opt;
  opt.fit.objective = ldc::LinesObjective::kParallelPerpendicular;
  calibrate(state, line_pattern_01(), opt);
}

void BM_CalibrateLinePattern01FixedCenter(benchmark::State& state) {
  ldc::LinesCalibrationOptions opt;
  opt.center = cv::Point2d(1155.82, 1219.26);  // discorpy's centre of distortion
  opt.fit.fit_center = false;
  calibrate(state, line_pattern_01(), opt);
}

// The test suite's grid: 640x480, 17x13 lines, pitch 44 px, barrel k1 = -6.4e-7, k2 = 3e-13.
void BM_CalibrateRenderedGrid640x480(benchmark::State& state) {
  ldc::ChoModel truth;
  truth.center = {331.5, 236.25};
  truth.k1 = -6.4e-7;
  truth.k2 = 3e-13;
  ldc::TargetSpec spec;
  spec.kind = ldc::TargetSpec::kLines;
  spec.cols = 17;
  spec.rows = 13;
  spec.pitch_px = 44;
  spec.feature_px = 3;
  spec.origin_x = truth.center.x;
  spec.origin_y = truth.center.y;
  const cv::Mat img =
      ldc::render_target(spec, ldc::cho_to_lens(truth, 640, 480), 640, 480, ldc::RenderOptions{});
  calibrate(state, img, {});
}

}  // namespace

BENCHMARK(BM_CalibrateLinePattern01)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_CalibrateLinePattern01Parallel)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_CalibrateLinePattern01FixedCenter)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_CalibrateRenderedGrid640x480)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_MAIN();

// SPDX-License-Identifier: Apache-2.0
// Timing of the single-image dot-pattern calibration on the discorpy sample images.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "calib/dots_calibrator.h"

namespace {

const std::string kData = LDC_SOURCE_DIR "/../shared/data/discorpy/";

// Decoded images are cached: the calibration alone is timed unless the name says "decode".
const cv::Mat& image(const std::string& name) {
  static std::map<std::string, cv::Mat> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, cv::imread(kData + name, cv::IMREAD_GRAYSCALE)).first;
  return it->second;
}

void report(benchmark::State& state, const ldc::DotsCalibration& c) {
  state.counters["dots"] = static_cast<double>(c.detection.dots.size());
  state.counters["hor_max"] = c.after.horizontal.all.max;
  state.counters["hor_mean"] = c.after.horizontal.all.mean;
  state.counters["ver_max"] = c.after.vertical.all.max;
  state.counters["ver_mean"] = c.after.vertical.all.mean;
  state.counters["xc"] = c.lens.xcenter;
  state.counters["yc"] = c.lens.ycenter;
}

void calibrate(benchmark::State& state, const std::string& name, int num_coef) {
  const cv::Mat& img = image(name);
  if (img.empty()) {
    state.SkipWithError(("sample image absent: " + kData + name).c_str());
    return;
  }
  ldc::DotsCalibrationOptions opt;
  opt.fit.num_coef = num_coef;
  ldc::DotsCalibration c;
  for (auto _ : state) {
    c = ldc::calibrate_dots(img, opt, name);
    benchmark::DoNotOptimize(c.lens.radial.data());
  }
  report(state, c);
}

// Default options everywhere except the fisheye, whose 5-coefficient fit folds in the corners.
void BM_CalibrateDots01(benchmark::State& state) {
  calibrate(state, "dot_pattern_01.jpg", 5);
}
void BM_CalibrateDots02(benchmark::State& state) {
  calibrate(state, "dot_pattern_02.jpg", 5);
}
void BM_CalibrateDots04(benchmark::State& state) {
  calibrate(state, "dot_pattern_04.jpg", 5);
}
void BM_CalibrateDots05(benchmark::State& state) {
  calibrate(state, "dot_pattern_05.jpg", 5);
}
void BM_CalibrateGoPro8NumCoef6(benchmark::State& state) {
  calibrate(state, "GoPro8_dot_pattern.jpg", 6);
}

// What discorpy's 6.0 s for demo_01 covers: reading the file and the whole calibration.
void BM_CalibrateDots01WithDecode(benchmark::State& state) {
  const std::string path = kData + "dot_pattern_01.jpg";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("sample image absent: " + path).c_str());
    return;
  }
  ldc::DotsCalibration c;
  for (auto _ : state) {
    c = ldc::calibrate_dots_file(path);
    benchmark::DoNotOptimize(c.lens.radial.data());
  }
  report(state, c);
}

void BM_DetectDots01(benchmark::State& state) {
  const cv::Mat& img = image("dot_pattern_01.jpg");
  if (img.empty()) {
    state.SkipWithError("sample image absent");
    return;
  }
  for (auto _ : state) {
    const ldc::DotDetection d = ldc::detect_dots(img);
    benchmark::DoNotOptimize(d.dots.data());
  }
}

BENCHMARK(BM_CalibrateDots01)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_CalibrateDots01WithDecode)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_DetectDots01)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CalibrateDots02)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CalibrateDots04)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CalibrateDots05)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CalibrateGoPro8NumCoef6)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

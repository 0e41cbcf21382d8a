// SPDX-License-Identifier: Apache-2.0
// Speed of the bit-accurate HLS model on a 1920x1080 frame, next to cv::remap (one thread).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "host/flows/vectors.h"
#include "host/hw/line_plan.h"
#include "host/hw/lut.h"
#include "host/lens/backward_map.h"
#include "host/sim/hls_model.h"

namespace {

struct Frame {
  cv::Mat src;
  ldc::DenseMap exact;
  cv::Mat map1, map2, fx, fy;
};

const Frame& frame() {
  static const Frame f = [] {
    Frame r;
    const std::string natural =
        std::string(LDC_SOURCE_DIR) + "/../shared/data/discorpy/laptop_camera_test_image.jpg";
    cv::Mat img =
        std::filesystem::exists(natural) ? cv::imread(natural, cv::IMREAD_GRAYSCALE) : cv::Mat();
    if (img.empty()) img = ldc::vector_test_image(1920, 1080, CV_8UC1, 8, 1);
    cv::resize(img, r.src, cv::Size(1920, 1080), 0, 0, cv::INTER_AREA);
    ldc::LensModel lens;
    lens.image_width = 1920;
    lens.image_height = 1080;
    lens.camera = ldc::CameraMatrix{1000, 1000, 959.5, 539.5};
    lens.brown = {-0.3, 0.1, 0, 0, 0, 0, 0, 0};
    r.exact = ldc::compute_backward_map(lens, ldc::make_output_geometry(lens, {}));
    r.fx.create(1080, 1920, CV_32FC1);
    r.fy.create(1080, 1920, CV_32FC1);
    for (int v = 0; v < 1080; ++v)
      for (int u = 0; u < 1920; ++u) {
        r.fx.at<float>(v, u) = static_cast<float>(r.exact.x[r.exact.index(u, v)]);
        r.fy.at<float>(v, u) = static_cast<float>(r.exact.y[r.exact.index(u, v)]);
      }
    cv::convertMaps(r.fx, r.fy, r.map1, r.map2, CV_16SC2);
    return r;
  }();
  return f;
}

void hls_model(benchmark::State& state, ldc::Preset preset) {
  const Frame& f = frame();
  const ldc::QuantizedLut lut = ldc::quantize_map(f.exact, preset, 1920, 1080);
  const ldc::LinePlan plan = ldc::plan_line_buffer(lut, 1920, 1080);
  for (auto _ : state) {
    ldc::HlsRun run = ldc::run_hls_model(f.src, ldc::PixelKind::kMono8, lut,
                                         {plan.line_rows, plan.latency_rows, 0});
    benchmark::DoNotOptimize(run.image.data);
  }
  state.SetItemsProcessed(state.iterations() * 1920 * 1080);
}

void BM_HlsModel_DefaultPreset(benchmark::State& s) {
  hls_model(s, ldc::Preset::kDefault);
}
void BM_HlsModel_OpenCvPreset(benchmark::State& s) {
  hls_model(s, ldc::Preset::kOpenCV);
}

void BM_CvRemap_FixedMaps(benchmark::State& state) {
  cv::setNumThreads(1);
  const Frame& f = frame();
  cv::Mat dst;
  for (auto _ : state) {
    cv::remap(f.src, dst, f.map1, f.map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
    benchmark::DoNotOptimize(dst.data);
  }
  state.SetItemsProcessed(state.iterations() * 1920 * 1080);
}

void BM_CvRemap_FloatMaps(benchmark::State& state) {
  cv::setNumThreads(1);
  const Frame& f = frame();
  cv::Mat dst;
  for (auto _ : state) {
    cv::remap(f.src, dst, f.fx, f.fy, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
    benchmark::DoNotOptimize(dst.data);
  }
  state.SetItemsProcessed(state.iterations() * 1920 * 1080);
}

BENCHMARK(BM_HlsModel_DefaultPreset)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_HlsModel_OpenCvPreset)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_CvRemap_FixedMaps)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_CvRemap_FloatMaps)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();

// SPDX-License-Identifier: Apache-2.0
// `ldc correct` as a library: image + core.json -> corrected image + error report.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "host/flows/generate.h"
#include "host/lens/error_stats.h"
#include "host/sim/hls_model.h"

namespace ldc {

struct CorrectOptions {
  std::string config;  ///< core.json
  std::string input;   ///< input image
  std::string output;  ///< corrected image ("" = do not write)
  std::string report;  ///< JSON report ("" = do not write)
  /// Which model runs the frame. Empty = the fast bit-exact engine (host/sim/fast_engine.h). The
  /// CLI passes run_hls_model for `--model hls` and run_rtl_model for `--model rtl` (ldc_host
  /// cannot link rtl_model/, which is built on top of it). It gets the whole loaded core, so a
  /// poly/radial/mesh core can run its own generator.
  std::function<HlsRun(const cv::Mat&, PixelKind, const LoadedCore&)> runner;
  std::string model_name = "fast";  ///< recorded in the report
  int threads = 0;                  ///< fast engine row bands; 0 = every hardware thread
  bool progress = false;            ///< video: a progress bar on stderr (the CLI: stderr is a TTY)
};

/// True for the video containers `ldc correct` reads and writes (.avi, .mp4, .m4v, .mov, .mkv).
bool is_video_path(const std::string& path);

struct CorrectResult {
  cv::Mat image;
  nlohmann::json report;
  std::string summary;          ///< a few lines for the terminal
  bool hardware_error = false;  ///< status flags beyond outside/partial_border were raised
  std::string status_names;
};

/// Converts `img` to the pixel format the core runs (pinned, or implied by the image).
/// ldc::Error if it cannot (e.g. a 16-bit image for a pinned 8-bit format).
cv::Mat image_for_format(const cv::Mat& img, PixelKind kind, const std::string& origin);

/// Corrects an image, or every frame of a video when options.input is a video (is_video_path):
/// the output video (.avi: MJPG, .mp4/.m4v/.mov: mp4v, .mkv: MJPG) keeps the input frame rate,
/// the report adds frames, frames per second of the model and the error statistics over the
/// whole sequence.
CorrectResult correct_image(const CorrectOptions& options);

/// The HLS C simulation and the cycle model are the compiled core (hls/ldc_config.h: 2048x2048,
/// 256 line-buffer rows, Q12 coordinates). ldc::Error(kCapacity) naming `model`, the compiled
/// capacity, what `core` (read from `config`) needs and "use --model fast" when it does not fit.
void check_compiled_model_fits(const LoadedCore& core, const std::string& config,
                               const std::string& model);

/// JSON of the statistics (shared by reports).
nlohmann::json to_json(const PixelErrorStats& s);
nlohmann::json to_json(const CoordErrorStats& s);
nlohmann::json to_json(const CoreStatusHost& s);

}  // namespace ldc

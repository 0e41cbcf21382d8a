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
  /// Which model runs the frame. Empty = run_hls_model. The CLI passes run_rtl_model here for
  /// `--model rtl` (ldc_host cannot link rtl_model/, which is built on top of it).
  /// It gets the whole loaded core, so a poly/radial/mesh core can run its own generator.
  std::function<HlsRun(const cv::Mat&, PixelKind, const LoadedCore&)> runner;
  std::string model_name = "hls";  ///< recorded in the report
};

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

CorrectResult correct_image(const CorrectOptions& options);

/// JSON of the statistics (shared by reports).
nlohmann::json to_json(const PixelErrorStats& s);
nlohmann::json to_json(const CoordErrorStats& s);
nlohmann::json to_json(const CoreStatusHost& s);

}  // namespace ldc

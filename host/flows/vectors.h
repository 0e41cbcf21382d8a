// SPDX-License-Identifier: Apache-2.0
// Golden vectors: a recipe -> per-case input, core.json, LUT ROMs, expected output, f64 reference.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "host/sim/hls_model.h"

namespace ldc {

constexpr int kVectorFormatVersion = 1;

/// Deterministic integer-only test image (no libm, so every machine makes the same bytes):
/// value noise on a coarse grid, bilinearly upsampled in integers, plus a checker of hard edges.
/// type: CV_8UC1, CV_8UC3 or CV_16UC1 (samples < 2^bits).
cv::Mat vector_test_image(int width, int height, int type, int bits, std::uint32_t seed);

/// Regenerates every case of `recipe_path` into out_dir (out_dir/<case>/...), plus
/// out_dir/manifest.json (format version, SHA-256 of every file, sorted). Returns the case names.
std::vector<std::string> generate_vectors(const std::string& recipe_path,
                                          const std::string& out_dir);

/// Hex text of a frame as the core's m_video TDATA: one word per line, raster order,
/// ceil(tdata_bits/4) lowercase digits (RGB: TDATA[7:0] = G, [15:8] = B, [23:16] = R).
std::string frame_to_hex(const cv::Mat& image, const std::string& pixel_format);
/// The vector pixel format of a tone stage's output: mono8/mono10/mono12 or rgb8 (RGB at 8 bits
/// only); ldc::Error naming `origin` otherwise.
std::string vector_output_pixel(PixelKind kind, int out_bits, const std::string& origin);
/// Inverse of frame_to_hex; ldc::Error on malformed text.
cv::Mat frame_from_hex(const std::string& text, int width, int height,
                       const std::string& pixel_format);

}  // namespace ldc

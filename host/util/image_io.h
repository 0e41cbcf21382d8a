// SPDX-License-Identifier: Apache-2.0
// Image files in and out (PNG/PGM/PPM/TIFF/JPEG through OpenCV), with checked errors.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace ldc {

/// Reads an image as stored (8 or 16 bits, 1 or 3 channels; a 4-channel image loses alpha).
/// ldc::Error naming the file if it is missing, unreadable or of an unsupported type.
cv::Mat read_image(const std::string& path);

/// Reads an image as one grey channel, keeping its depth (IMREAD_GRAYSCALE | IMREAD_ANYDEPTH),
/// as the calibrators want their target images. ldc::Error(kInput) "<path>: cannot read the
/// image (...)" if it is missing or not an image.
cv::Mat read_gray_image(const std::string& path);

/// Writes atomically (temporary + rename); the format follows the extension.
void write_image(const std::string& path, const cv::Mat& image);

/// Writes a CV_32FC1 matrix as a 32-bit float TIFF, atomically.
void write_float_tiff(const std::string& path, const cv::Mat& image);

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Image files in and out (PNG/PGM/PPM/TIFF/JPEG through OpenCV), with checked errors.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ldc {

/// Reads an image as stored (8 or 16 bits, 1 or 3 channels; a 4-channel image loses alpha).
/// ldc::Error naming the file if it is missing, unreadable or of an unsupported type.
/// The file is first checked for completeness (check_image_complete): a truncated JPEG, PNG or
/// TIFF is refused instead of decoded into a partly grey picture.
cv::Mat read_image(const std::string& path);

/// Reads an image as one grey channel, keeping its depth (IMREAD_GRAYSCALE | IMREAD_ANYDEPTH),
/// as the calibrators want their target images. ldc::Error(kInput) "<path>: cannot read the
/// image (...)" if it is missing, truncated/corrupt (check_image_file) or not an image.
cv::Mat read_gray_image(const std::string& path);

/// Reads the file and runs check_image_complete on it, for readers that decode with their own
/// cv::imread flags (the calibrators, external float-TIFF maps). ldc::Error (kInput) naming the
/// file if it is missing, a directory, or truncated/corrupt.
void check_image_file(const std::string& path);

/// Structural check of an encoded image before decoding: a JPEG must reach its end-of-image
/// marker (FFD9) through well-formed segments; a PNG must reach IEND with every chunk's CRC
/// matching; a classic TIFF's strips or tiles must lie inside the file. Other formats pass
/// (the decoder checks them). ldc::Error (kInput) naming `path` and the problem otherwise.
void check_image_complete(const std::string& path, const std::vector<std::uint8_t>& bytes);

/// Writes atomically (temporary + rename); the format follows the extension.
void write_image(const std::string& path, const cv::Mat& image);

/// Writes a CV_32FC1 matrix as a 32-bit float TIFF, atomically.
void write_float_tiff(const std::string& path, const cv::Mat& image);

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Checked image I/O over cv::imread / cv::imwrite.
#include "host/util/image_io.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {

cv::Mat read_image(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file", Error::kInput);
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot decode image: " + e.what(), Error::kInput);
  }
  if (img.empty())
    throw Error(path + ": not a readable image (PNG, PGM/PPM, TIFF, JPEG)", Error::kInput);
  if (img.depth() != CV_8U && img.depth() != CV_16U)
    throw Error(path + ": unsupported sample type (only 8- and 16-bit integer images)",
                Error::kInput);
  if (img.channels() == 4) {
    cv::Mat bgr;
    cv::cvtColor(img, bgr, cv::COLOR_BGRA2BGR);
    img = bgr;
  }
  if (img.channels() != 1 && img.channels() != 3)
    throw Error(path + ": " + std::to_string(img.channels()) + " channels (need 1 or 3)",
                Error::kInput);
  return img;
}

cv::Mat read_gray_image(const std::string& path) {
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot read the image (" + e.what() + ")", Error::kInput);
  }
  if (image.empty())
    throw Error(path + ": cannot read the image (missing or not an image)", Error::kInput);
  return image;
}

void write_image(const std::string& path, const cv::Mat& image) {
  atomic_write(path, [&](const std::string& tmp) {
    bool ok = false;
    try {
      ok = cv::imwrite(tmp, image);
    } catch (const cv::Exception& e) {
      throw Error(path + ": cannot encode image: " + e.what(), Error::kOutput);
    }
    if (!ok) throw Error(path + ": cannot write image (unknown extension?)", Error::kOutput);
  });
}

void write_float_tiff(const std::string& path, const cv::Mat& image) {
  if (image.type() != CV_32FC1)
    throw Error(path + ": float TIFF needs a CV_32FC1 matrix", Error::kOutput);
  write_image(path, image);
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// OpenCV exceptions as text for ldc::Error messages.
#include "host/util/cv_error.h"

#include <cctype>
#include <cstddef>
#include <cstdint>

#include "host/util/error.h"

namespace ldc {

std::string cv_reason(const cv::Exception& e) {
  std::string s = e.err;
  if (e.code == cv::Error::StsParseError && !e.func.empty()) {
    s = e.func;
    const std::size_t close = s.find("): ");
    if (!s.empty() && s[0] == '(' && close != std::string::npos)
      s = "parse error at line " + s.substr(1, close - 1) + ": " + s.substr(close + 3);
  }
  if (s.empty()) s = e.what();
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

void check_matrix_size(const cv::FileNode& node, std::size_t file_bytes, const std::string& origin,
                       const std::string& key) {
  if (!node.isMap()) return;
  const cv::FileNode rows = node["rows"], cols = node["cols"];
  if (rows.empty() && cols.empty()) return;
  // OpenCV reads a non-integer rows/cols as some number and allocates that (found by fuzzing).
  if (!rows.isInt() || !cols.isInt())
    throw Error(origin + ": key '" + key + "' must give rows and cols as integers", Error::kInput);
  const std::int64_t r = static_cast<int>(rows), c = static_cast<int>(cols);
  if (r < 0 || c < 0) return;
  if (r * c > static_cast<std::int64_t>(file_bytes))
    throw Error(origin + ": key '" + key + "' declares " + std::to_string(r) + "x" +
                    std::to_string(c) + " values but the file has only " +
                    std::to_string(file_bytes) + " bytes",
                Error::kInput);
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Reads a backward map computed elsewhere (OpenCV FileStorage matrices or 32-bit float TIFFs).
#include "host/lens/external_map.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "host/util/cv_error.h"
#include "host/util/error.h"
#include "host/util/file_util.h"
#include "host/util/image_io.h"

namespace ldc {
namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string type_name(int type) {
  static const char* const kDepth[] = {"8U", "8S", "16U", "16S", "32S", "32F", "64F", "16F"};
  return std::string("CV_") + kDepth[CV_MAT_DEPTH(type)] + "C" + std::to_string(CV_MAT_CN(type));
}

cv::Mat read_tiff(const std::string& path) {
  check_image_file(path);  // missing, a directory, truncated: the project's message
  cv::Mat m;
  try {
    m = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(path + ": OpenCV cannot read the TIFF: " + cv_reason(e), Error::kInput);
  }
  if (m.empty()) throw Error(path + ": OpenCV cannot read the TIFF", Error::kInput);
  if (m.type() != CV_32FC1)
    throw Error(path + ": the map TIFF must be 32-bit float, one channel (CV_32FC1); it is " +
                    type_name(m.type()),
                Error::kInput);
  return m;
}

cv::Mat read_filestorage_nodes(const std::string& path, bool is_x) {
  const std::string text = read_file_text(path);
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& e) {
    throw Error(path + ": OpenCV FileStorage cannot parse it: " + cv_reason(e), Error::kInput);
  }
  if (!fs.isOpened()) throw Error(path + ": OpenCV FileStorage cannot parse it", Error::kInput);
  const std::vector<std::string> names = is_x ? std::vector<std::string>{"map_x", "mapx", "x"}
                                              : std::vector<std::string>{"map_y", "mapy", "y"};
  cv::FileNode node;
  std::string key;
  for (const std::string& n : names) {
    const cv::FileNode c = fs[n];
    if (!c.empty() && !c.isNone()) {
      node = c;
      key = n;
      break;
    }
  }
  if (key.empty()) {
    const cv::FileNode root = fs.root();
    for (cv::FileNodeIterator it = root.begin(); it != root.end(); ++it) {
      const cv::FileNode c = *it;
      if (c.isMap() && !c["rows"].empty() && !c["cols"].empty() && !c["data"].empty()) {
        node = c;
        key = c.name();
        break;
      }
    }
  }
  if (key.empty())
    throw Error(path + ": no matrix found (expected a node named " + names[0] + ", " + names[1] +
                    " or " + names[2] + ", or any top-level opencv-matrix)",
                Error::kInput);
  check_matrix_size(node, text.size(), path, key);
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception& e) {
    throw Error(path + ": key '" + key + "' is not a readable opencv-matrix: " + cv_reason(e),
                Error::kInput);
  }
  if (m.empty()) throw Error(path + ": key '" + key + "' is not an opencv-matrix", Error::kInput);
  if (m.type() != CV_32FC1 && m.type() != CV_64FC1)
    throw Error(path + ": key '" + key +
                    "' must be CV_32FC1 or CV_64FC1 (dt f or d, one channel); "
                    "it is " +
                    type_name(m.type()),
                Error::kInput);
  return m;
}

// OpenCV's node accessors assert (cv::Exception) on a document of the wrong shape, e.g. fs[key]
// when the top level is a sequence: a malformed file, not an internal error (found by fuzzing,
// testbench/fuzz/corpus/map_yml).
cv::Mat read_filestorage(const std::string& path, bool is_x) {
  try {
    return read_filestorage_nodes(path, is_x);
  } catch (const cv::Exception& e) {
    throw Error(path + ": OpenCV FileStorage cannot read it: " + cv_reason(e), Error::kInput);
  }
}

cv::Mat read_one(const std::string& path, bool is_x) {
  const std::string ext = lower_extension(path);
  if (ext == "tif" || ext == "tiff") return read_tiff(path);
  if (ext == "yml" || ext == "yaml" || ext == "xml" || ext == "json")
    return read_filestorage(path, is_x);
  throw Error(path + ": unknown map file type '." + ext +
                  "' (expected .tif/.tiff, or OpenCV FileStorage .yml/.yaml/.xml/.json)",
              Error::kInput);
}

}  // namespace

DenseMap load_external_map(const std::string& path_x, const std::string& path_y) {
  const cv::Mat mx = read_one(path_x, true);
  const cv::Mat my = read_one(path_y, false);
  if (mx.size() != my.size())
    throw Error("external map: " + path_x + " is " + std::to_string(mx.cols) + "x" +
                    std::to_string(mx.rows) + " but " + path_y + " is " + std::to_string(my.cols) +
                    "x" + std::to_string(my.rows) + "; both must have the same size",
                Error::kInput);
  cv::Mat dx, dy;
  mx.convertTo(dx, CV_64F);
  my.convertTo(dy, CV_64F);
  DenseMap map(dx.cols, dx.rows);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int v = 0; v < dx.rows; ++v) {
    const double* px = dx.ptr<double>(v);
    const double* py = dy.ptr<double>(v);
    for (int u = 0; u < dx.cols; ++u) {
      const std::size_t i = map.index(u, v);
      const bool ok = std::isfinite(px[u]) && std::isfinite(py[u]);
      map.x[i] = ok ? px[u] : nan;
      map.y[i] = ok ? py[u] : nan;
    }
  }
  return map;
}

}  // namespace ldc

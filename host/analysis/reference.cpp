// SPDX-License-Identifier: Apache-2.0
// Double-precision bilinear remap (see reference.h for the border rule).
#include "host/analysis/reference.h"

#include <cmath>
#include <string>

#include "host/util/error.h"

namespace ldc {
namespace {

template <typename T>
void remap_typed(const cv::Mat& src, const DenseMap& map, double border_value, cv::Mat& dst) {
  const int w = src.cols;
  const int h = src.rows;
  const int ch = src.channels();
  for (int v = 0; v < map.height; ++v) {
    double* row = dst.ptr<double>(v);
    for (int u = 0; u < map.width; ++u) {
      const std::size_t i = map.index(u, v);
      double* out = row + static_cast<std::ptrdiff_t>(u) * ch;
      const double x = map.x[i];
      const double y = map.y[i];
      // Every tap outside when x < -1, x >= W (x0 + 1 < 0 or x0 > W - 1); same for y.
      if (!map.valid(i) || x < -1.0 || x >= w || y < -1.0 || y >= h) {
        for (int c = 0; c < ch; ++c) out[c] = border_value;
        continue;
      }
      const double xf = std::floor(x);
      const double yf = std::floor(y);
      const double fx = x - xf;
      const double fy = y - yf;
      const int x0 = static_cast<int>(xf);
      const int y0 = static_cast<int>(yf);
      const double weight[2][2] = {{(1.0 - fx) * (1.0 - fy), fx * (1.0 - fy)},
                                   {(1.0 - fx) * fy, fx * fy}};
      for (int c = 0; c < ch; ++c) out[c] = 0.0;
      for (int dy = 0; dy < 2; ++dy) {
        const int sy = y0 + dy;
        const bool row_in = sy >= 0 && sy < h;
        const T* src_row = row_in ? src.ptr<T>(sy) : nullptr;
        for (int dx = 0; dx < 2; ++dx) {
          const int sx = x0 + dx;
          const double wt = weight[dy][dx];
          if (row_in && sx >= 0 && sx < w) {
            const T* p = src_row + static_cast<std::ptrdiff_t>(sx) * ch;
            for (int c = 0; c < ch; ++c) out[c] += wt * static_cast<double>(p[c]);
          } else {
            for (int c = 0; c < ch; ++c) out[c] += wt * border_value;
          }
        }
      }
    }
  }
}

}  // namespace

cv::Mat reference_remap(const cv::Mat& src, const DenseMap& map, double border_value) {
  const int depth = src.depth();
  const int ch = src.channels();
  if ((depth != CV_8U && depth != CV_16U) || (ch != 1 && ch != 3)) {
    throw Error("reference_remap: source must be 8- or 16-bit with 1 or 3 channels, got type " +
                std::to_string(src.type()));
  }
  if (src.empty() || src.dims != 2) throw Error("reference_remap: empty source image");
  const std::size_t n = static_cast<std::size_t>(map.width < 0 ? 0 : map.width) *
                        static_cast<std::size_t>(map.height < 0 ? 0 : map.height);
  if (map.width < 0 || map.height < 0 || map.x.size() != n || map.y.size() != n) {
    throw Error("reference_remap: map is " + std::to_string(map.width) + "x" +
                std::to_string(map.height) + " but holds " + std::to_string(map.x.size()) + "/" +
                std::to_string(map.y.size()) + " x/y entries");
  }
  cv::Mat dst(map.height, map.width, CV_MAKETYPE(CV_64F, ch));
  if (n == 0) return dst;
  if (depth == CV_8U) {
    remap_typed<std::uint8_t>(src, map, border_value, dst);
  } else {
    remap_typed<std::uint16_t>(src, map, border_value, dst);
  }
  return dst;
}

cv::Mat round_reference(const cv::Mat& ref, int depth, int max_value) {
  if (ref.depth() != CV_64F) throw Error("round_reference: reference must be CV_64F");
  const int limit = depth == CV_8U ? 255 : depth == CV_16U ? 65535 : -1;
  if (limit < 0) throw Error("round_reference: depth must be CV_8U or CV_16U");
  if (max_value < 0 || max_value > limit) {
    throw Error("round_reference: max_value " + std::to_string(max_value) +
                " does not fit the output depth");
  }
  const int ch = ref.channels();
  cv::Mat out(ref.rows, ref.cols, CV_MAKETYPE(depth, ch));
  for (int v = 0; v < ref.rows; ++v) {
    const double* r = ref.ptr<double>(v);
    for (int k = 0; k < ref.cols * ch; ++k) {
      double q = std::floor(r[k] + 0.5);
      if (!(q >= 0.0)) q = 0.0;  // also maps NaN to 0
      if (q > max_value) q = max_value;
      if (depth == CV_8U) {
        out.ptr<std::uint8_t>(v)[k] = static_cast<std::uint8_t>(q);
      } else {
        out.ptr<std::uint16_t>(v)[k] = static_cast<std::uint16_t>(q);
      }
    }
  }
  return out;
}

}  // namespace ldc

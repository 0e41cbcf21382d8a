// SPDX-License-Identifier: Apache-2.0
// Pixel and coordinate error statistics (see error_stats.h).
#include "host/lens/error_stats.h"

#include <cmath>
#include <limits>
#include <string>

#include "host/util/error.h"

namespace ldc {
namespace {

template <typename T>
void accumulate_pixels(const cv::Mat& out, const cv::Mat& ref, int max_value, PixelErrorStats& s,
                       double& sum_abs) {
  const int ch = out.channels();
  for (int v = 0; v < out.rows; ++v) {
    const T* o = out.ptr<T>(v);
    const double* r = ref.ptr<double>(v);
    for (int u = 0; u < out.cols; ++u) {
      for (int c = 0; c < ch; ++c) {
        const std::size_t k = static_cast<std::size_t>(u) * static_cast<std::size_t>(ch) +
                              static_cast<std::size_t>(c);
        const double rv = r[k];
        if (!std::isfinite(rv)) {
          throw Error("pixel_error_stats: reference sample at (" + std::to_string(u) + ", " +
                      std::to_string(v) + ") channel " + std::to_string(c) + " is not finite");
        }
        const double ov = static_cast<double>(o[k]);
        const double abs_err = std::fabs(ov - rv);
        if (s.samples == 0 || abs_err > s.max_abs) {
          s.max_abs = abs_err;
          s.worst_u = u;
          s.worst_v = v;
          s.worst_channel = c;
        }
        sum_abs += abs_err;
        double rounded = std::floor(rv + 0.5);
        if (rounded < 0.0) rounded = 0.0;
        if (rounded > max_value) rounded = max_value;
        const double diff = std::fabs(ov - rounded);
        const std::size_t bin = diff >= 3.0 ? 3 : static_cast<std::size_t>(diff);
        ++s.histogram[bin];
        if (bin != 0) ++s.not_correctly_rounded;
        ++s.samples;
      }
    }
  }
}

CoordErrorStats coord_stats(const DenseMap& exact, const DenseMap& approx, bool restrict_to_src,
                            int src_w, int src_h) {
  if (exact.width != approx.width || exact.height != approx.height ||
      exact.x.size() != approx.x.size() || exact.y.size() != approx.y.size() ||
      exact.x.size() != exact.y.size()) {
    throw Error("coord_error_stats: maps differ in size (" + std::to_string(exact.width) + "x" +
                std::to_string(exact.height) + " vs " + std::to_string(approx.width) + "x" +
                std::to_string(approx.height) + ")");
  }
  const std::size_t n = static_cast<std::size_t>(exact.width < 0 ? 0 : exact.width) *
                        static_cast<std::size_t>(exact.height < 0 ? 0 : exact.height);
  if (exact.x.size() != n) {
    throw Error("coord_error_stats: map holds " + std::to_string(exact.x.size()) +
                " entries, expected " + std::to_string(n));
  }
  CoordErrorStats s;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int v = 0; v < exact.height; ++v) {
    for (int u = 0; u < exact.width; ++u) {
      const std::size_t i = exact.index(u, v);
      if (!exact.valid(i)) continue;
      if (restrict_to_src &&
          (exact.x[i] < -1.0 || exact.x[i] > src_w || exact.y[i] < -1.0 || exact.y[i] > src_h)) {
        continue;
      }
      const double e = approx.valid(i)
                           ? std::hypot(approx.x[i] - exact.x[i], approx.y[i] - exact.y[i])
                           : std::numeric_limits<double>::infinity();
      if (s.count == 0 || e > s.max) {
        s.max = e;
        s.worst_u = u;
        s.worst_v = v;
      }
      sum += e;
      sum_sq += e * e;
      ++s.count;
    }
  }
  if (s.count > 0) {
    const double count = static_cast<double>(s.count);
    s.mean = sum / count;
    s.rms = std::sqrt(sum_sq / count);
  }
  return s;
}

}  // namespace

PixelErrorStats pixel_error_stats(const cv::Mat& out, const cv::Mat& ref, int max_value) {
  const int depth = out.depth();
  const int ch = out.channels();
  if ((depth != CV_8U && depth != CV_16U) || (ch != 1 && ch != 3)) {
    throw Error("pixel_error_stats: output must be 8- or 16-bit with 1 or 3 channels");
  }
  if (ref.depth() != CV_64F || ref.channels() != ch || ref.size() != out.size()) {
    throw Error("pixel_error_stats: reference must be CV_64F with the output's size and channels");
  }
  const int limit = depth == CV_8U ? 255 : 65535;
  if (max_value < 0 || max_value > limit) {
    throw Error("pixel_error_stats: max_value " + std::to_string(max_value) +
                " outside the output depth");
  }
  PixelErrorStats s;
  double sum_abs = 0.0;
  if (depth == CV_8U) {
    accumulate_pixels<std::uint8_t>(out, ref, max_value, s, sum_abs);
  } else {
    accumulate_pixels<std::uint16_t>(out, ref, max_value, s, sum_abs);
  }
  if (s.samples > 0) {
    const double samples = static_cast<double>(s.samples);
    s.mean_abs = sum_abs / samples;
    s.frac_not_correctly_rounded = static_cast<double>(s.not_correctly_rounded) / samples;
  }
  return s;
}

CoordErrorStats coord_error_stats(const DenseMap& exact, const DenseMap& approx) {
  return coord_stats(exact, approx, false, 0, 0);
}

CoordErrorStats coord_error_stats_in_source(const DenseMap& exact, const DenseMap& approx,
                                            int src_w, int src_h) {
  if (src_w < 1 || src_h < 1) {
    throw Error("coord_error_stats_in_source: source size " + std::to_string(src_w) + "x" +
                std::to_string(src_h) + " is empty");
  }
  return coord_stats(exact, approx, true, src_w, src_h);
}

}  // namespace ldc

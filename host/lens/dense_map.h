// SPDX-License-Identifier: Apache-2.0
// The exact backward map: for every output pixel, the source position in double precision.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace ldc {

/// Output pixel (u, v) -> source pixel (x[i], y[i]), i = v * width + u, pixel centres at integer
/// coordinates (OpenCV's convention). NaN marks an output pixel with no source (clipped region).
struct DenseMap {
  int width = 0;
  int height = 0;
  std::vector<double> x;
  std::vector<double> y;

  DenseMap() = default;
  DenseMap(int w, int h)
      : width(w),
        height(h),
        x(static_cast<std::size_t>(w) * static_cast<std::size_t>(h)),
        y(static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {}
  std::size_t index(int u, int v) const {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(u);
  }
  bool valid(std::size_t i) const { return std::isfinite(x[i]) && std::isfinite(y[i]); }
};

}  // namespace ldc

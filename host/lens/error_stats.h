// SPDX-License-Identifier: Apache-2.0
// Error statistics: integer output vs the double reference, and approximate vs exact maps.
#pragma once

#include <array>
#include <cstddef>
#include <opencv2/core.hpp>

#include "host/lens/dense_map.h"

namespace ldc {

/// Output samples vs the unrounded reference. Channels are counted as separate samples.
struct PixelErrorStats {
  double max_abs = 0, mean_abs = 0;       ///< |out - ref| over all samples (ref unrounded)
  double frac_not_correctly_rounded = 0;  ///< not_correctly_rounded / samples (0 if no samples)
  std::size_t samples = 0, not_correctly_rounded = 0;
  /// Counts of |out - r| == 0, 1, 2, >= 3 with r = round_half_up(ref) clamped to [0, max_value].
  std::array<std::size_t, 4> histogram{};
  int worst_u = -1, worst_v = -1, worst_channel = -1;  ///< first sample reaching max_abs
};

/// `out`: CV_8U or CV_16U, 1 or 3 channels; `ref`: CV_64F with the same size and channels.
/// round_half_up(r) = floor(r + 0.5). Throws ldc::Error on a size/type mismatch, a max_value
/// outside the depth of `out`, or a non-finite reference sample (naming its position).
PixelErrorStats pixel_error_stats(const cv::Mat& out, const cv::Mat& ref, int max_value);

/// Euclidean distance |approx - exact| in source pixels.
struct CoordErrorStats {
  double max = 0, mean = 0, rms = 0;
  std::size_t count = 0;           ///< pixels compared
  int worst_u = -1, worst_v = -1;  ///< first output pixel reaching max
};

/// Over every output pixel valid (finite) in `exact`; pixels invalid in exact are skipped. A pixel
/// valid in exact but NaN/infinite in approx has infinite error: max, mean and rms become
/// +infinity and worst_u/worst_v name the first such pixel. Throws ldc::Error if the map sizes
/// differ. All fields are 0 (worst -1) when no pixel is compared.
CoordErrorStats coord_error_stats(const DenseMap& exact, const DenseMap& approx);

/// As coord_error_stats, restricted to pixels whose exact source lies in [-1, W] x [-1, H]
/// (inclusive) of a src_w x src_h source: pixels mapping farther out only produce the border
/// value, so their coordinate error is irrelevant. Throws ldc::Error if src_w or src_h < 1.
CoordErrorStats coord_error_stats_in_source(const DenseMap& exact, const DenseMap& approx,
                                            int src_w, int src_h);

}  // namespace ldc

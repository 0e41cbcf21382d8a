// SPDX-License-Identifier: Apache-2.0
// Line-buffer planning: from the quantized LUT, the rows each output row needs, N and L.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hls/ldc_config.h"
#include "host/hw/lut.h"

namespace ldc {

/// The schedule of hls/ldc_core.h: output row y is produced in input row period y + L and may
/// read source rows [y + L - N + 1, y + L - 1]. For every output row the planner finds the span
/// [lo, hi] of source rows its fetched taps need (taps outside the source are not fetched), then
///   L = max(0, max_y (hi(y) - y + 1))      (every needed row has fully arrived), and
///   N = max(2, max_y (y + L - lo(y) + 1))  (none has been overwritten yet).
/// A larger L only raises N, so this (N, L) is the minimum for the raster schedule in which the
/// input is never stalled and each row period emits one output row.
struct LinePlan {
  int src_width = 0, src_height = 0, out_width = 0, out_height = 0;
  int line_rows = 0;                ///< N
  int latency_rows = 0;             ///< L
  int max_row_span = 0;             ///< max_y (hi - lo + 1): rows one output row touches
  int row_for_n = -1;               ///< an output row that sets N
  int row_for_l = -1;               ///< an output row that sets L
  std::vector<int> row_lo, row_hi;  ///< per output row; -1/-1 when it fetches nothing
  int period_rows = 0;              ///< max(H_in, L + H_out)
  int period_cols = 0;              ///< max(W_in, W_out)
  std::int64_t cycles_per_frame() const {
    return static_cast<std::int64_t>(period_rows) * period_cols;
  }
  /// Line-buffer memory for `bits_per_pixel`: N rounded up to even rows (two row-parity banks)
  /// of the compiled maximum line width.
  std::int64_t buffer_bits(int bits_per_pixel, int max_width) const;
};

LinePlan plan_line_buffer(const QuantizedLut& lut, int src_width, int src_height);

/// What a synthesized core holds: the LutCore template's kMaxW, kMaxH, kMaxRows. The default is
/// the build of hls/ldc_config.h; a synthesis for larger frames chooses other values.
struct CoreCapacity {
  int max_width = hw::kMaxWidth;
  int max_height = hw::kMaxHeight;
  int max_line_rows = hw::kMaxLineRows;
};

/// The smallest capacity the plan fits: the widest and tallest frame side and N.
CoreCapacity capacity_needed(const LinePlan& plan);

/// Throws ldc::Error(kCapacity) if the plan does not fit `cap` (N above max_line_rows, sizes
/// above max_width/max_height, L above max_height), naming the number needed and the capacity.
void check_capacity(const LinePlan& plan, const CoreCapacity& cap);
/// check_capacity against the compiled core of hls/ldc_config.h.
void check_capacity(const LinePlan& plan);

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Minimal line-buffer rows and latency for the core's raster schedule.
#include "host/hw/line_plan.h"

#include <algorithm>

#include "hls/ldc_config.h"
#include "host/util/error.h"

namespace ldc {

namespace {
std::int64_t floor_shift(std::int64_t raw, int f) {
  return raw >= 0 ? (raw >> f) : -((-raw + (std::int64_t{1} << f) - 1) >> f);
}
}  // namespace

std::int64_t LinePlan::buffer_bits(int bits_per_pixel, int max_width) const {
  const std::int64_t rows_even = (line_rows + 1) / 2 * 2;
  return rows_even * max_width * bits_per_pixel;
}

LinePlan plan_line_buffer(const QuantizedLut& lut, int src_width, int src_height) {
  LinePlan p;
  p.src_width = src_width;
  p.src_height = src_height;
  p.out_width = lut.width;
  p.out_height = lut.height;
  p.row_lo.assign(static_cast<std::size_t>(lut.height), -1);
  p.row_hi.assign(static_cast<std::size_t>(lut.height), -1);
  const int f = lut.format.frac_bits;
  for (int v = 0; v < lut.height; ++v) {
    int lo = src_height, hi = -1;
    for (int u = 0; u < lut.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(lut.width) +
                            static_cast<std::size_t>(u);
      if (lut.x[i] == lut.format.outside_raw) continue;
      const std::int64_t x0 = floor_shift(lut.x[i], f);
      const std::int64_t y0 = floor_shift(lut.y[i], f);
      // Rows whose tap is fetched: row inside and at least one of the two columns inside.
      const bool col_inside = (x0 >= 0 && x0 < src_width) || (x0 + 1 >= 0 && x0 + 1 < src_width);
      if (!col_inside) continue;
      for (std::int64_t r = y0; r <= y0 + 1; ++r) {
        if (r < 0 || r >= src_height) continue;
        lo = std::min(lo, static_cast<int>(r));
        hi = std::max(hi, static_cast<int>(r));
      }
    }
    if (hi >= 0) {
      p.row_lo[static_cast<std::size_t>(v)] = lo;
      p.row_hi[static_cast<std::size_t>(v)] = hi;
      p.max_row_span = std::max(p.max_row_span, hi - lo + 1);
    }
  }
  int lat = 0;
  for (int v = 0; v < lut.height; ++v) {
    const int hi = p.row_hi[static_cast<std::size_t>(v)];
    if (hi >= 0 && hi - v + 1 > lat) {
      lat = hi - v + 1;
      p.row_for_l = v;
    }
  }
  int rows = 2;
  for (int v = 0; v < lut.height; ++v) {
    const int lo = p.row_lo[static_cast<std::size_t>(v)];
    if (lo >= 0 && v + lat - lo + 1 > rows) {
      rows = v + lat - lo + 1;
      p.row_for_n = v;
    }
  }
  p.latency_rows = lat;
  p.line_rows = rows;
  p.period_rows = std::max(src_height, lat + lut.height);
  p.period_cols = std::max(src_width, lut.width);
  return p;
}

CoreCapacity capacity_needed(const LinePlan& plan) {
  CoreCapacity c;
  c.max_width = std::max(plan.src_width, plan.out_width);
  c.max_height = std::max({plan.src_height, plan.out_height, plan.latency_rows});
  c.max_line_rows = plan.line_rows;
  return c;
}

void check_capacity(const LinePlan& plan, const CoreCapacity& cap) {
  if (plan.src_width < 2 || plan.src_height < 2)
    throw Error("source must be at least 2x2 pixels", Error::kInput);
  if (plan.line_rows > cap.max_line_rows)
    throw Error("line buffer too small for this map: it needs N = " +
                    std::to_string(plan.line_rows) + " source rows (output row " +
                    std::to_string(plan.row_for_n) + " reads back to source row " +
                    std::to_string(plan.row_lo[static_cast<std::size_t>(plan.row_for_n)]) +
                    " with latency L = " + std::to_string(plan.latency_rows) +
                    "), the core's capacity is " + std::to_string(cap.max_line_rows) + " rows",
                Error::kCapacity);
  if (plan.src_width > cap.max_width || plan.out_width > cap.max_width)
    throw Error("line width " + std::to_string(std::max(plan.src_width, plan.out_width)) +
                    " exceeds the core's capacity of " + std::to_string(cap.max_width) +
                    " pixels per line",
                Error::kCapacity);
  if (plan.src_height > cap.max_height || plan.out_height > cap.max_height)
    throw Error("frame height " + std::to_string(std::max(plan.src_height, plan.out_height)) +
                    " exceeds the core's capacity of " + std::to_string(cap.max_height) + " lines",
                Error::kCapacity);
  if (plan.latency_rows > cap.max_height)
    throw Error("latency L = " + std::to_string(plan.latency_rows) +
                    " exceeds the core's capacity of " + std::to_string(cap.max_height) + " lines",
                Error::kCapacity);
}

void check_capacity(const LinePlan& plan) {
  check_capacity(plan, CoreCapacity{});
}

}  // namespace ldc

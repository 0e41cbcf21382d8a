// SPDX-License-Identifier: Apache-2.0
// The fast bit-exact engine: LutCore's pixels and status (hls/ldc_core.h) at remap speed.
//
// Same arithmetic as the core, bit for bit: the LUT coordinate split into floor and fraction, the
// fraction rounded half up to B weight bits, the exact separable bilinear sum and its one
// rounding, the border rule, the status flags and counters, and the schedule-violation rule (a
// tap inside the source on a row the line-buffer plan does not hold in row period y + L makes the
// pixel the border value and counts). Formats are runtime values (lut.format: F, B, coordinate
// bits), so every precision sweep runs without a compiled instantiation. Oracle: run_hls_model
// (testbench/host/sim/test_fast_engine.cpp compares every pixel and counter).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "hls/ldc_config.h"
#include "host/hw/lut.h"
#include "host/sim/hls_model.h"

namespace ldc {

/// The capacity the engine checks, as LutCore's template parameters (kStatusConfigError when the
/// registers exceed it). The default is the compiled HLS core's, so the status matches.
struct FastCapacity {
  int max_width = hw::kMaxWidth;
  int max_height = hw::kMaxHeight;
  int max_line_rows = hw::kMaxLineRows;
};

struct FastOptions {
  int threads = 1;  ///< output row bands run in parallel; 0 = std::thread::hardware_concurrency
  FastCapacity capacity;
};

/// A LUT prepared for one source size, pixel format and register set: per output pixel the
/// element offset of its top-left tap, its two weights and its class. The status depends only on
/// these, so it is computed once; run() then corrects any number of frames.
class FastEngine {
 public:
  FastEngine(PixelKind kind, const QuantizedLut& lut, int src_width, int src_height,
             const CoreRegisters& regs, const FastOptions& options = {});

  /// The status every frame of this configuration ends with (what CoreStatus reads back).
  const CoreStatusHost& status() const { return status_; }
  bool config_error() const { return (status_.flags & hw::kStatusConfigError) != 0; }
  PixelKind kind() const { return kind_; }
  int out_width() const { return out_w_; }
  int out_height() const { return out_h_; }

  /// Corrects one frame. ldc::Error(kInput) as run_hls_model: wrong image type or size, or a
  /// sample above the pixel format. A config-error engine returns the all-zero frame.
  cv::Mat run(const cv::Mat& src) const;

 private:
  /// One output pixel: top-left tap offset in samples, weights UQ1.B, class in the weight MSBs.
  struct Tap {
    std::int32_t off;
    std::uint16_t ax, ay;
  };
  template <class S, int kCn, class Acc>
  void run_rows(const cv::Mat& src, cv::Mat& dst, int y_begin, int y_end) const;
  void check_source(const cv::Mat& src) const;

  PixelKind kind_;
  int in_w_, in_h_, out_w_, out_h_, weight_bits_, threads_;
  std::uint32_t border_;  ///< one sample, masked to the format
  std::vector<Tap> taps_;
  CoreStatusHost status_;
};

/// run_hls_model's contract (same image, status; the stream leftovers are zero) through the fast
/// engine: FastEngine(kind, lut, src size, regs, options).run(src).
HlsRun run_fast_model(const cv::Mat& src, PixelKind kind, const QuantizedLut& lut,
                      const CoreRegisters& regs, const FastOptions& options = {});

}  // namespace ldc

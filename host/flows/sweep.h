// SPDX-License-Identifier: Apache-2.0
// Precision sweeps: the quantized generator and the bit-accurate pixel datapath over ranges of
// word lengths, against the exact map and the f64 reference; CSV, JSON and PNG outputs and the
// cheapest format that meets the bounds.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "host/flows/generate.h"
#include "host/hw/coord_modes.h"
#include "host/lens/error_stats.h"

namespace ldc {

struct SweepPoint {
  GenFormat format;
  GenCoordError coord;    ///< quantized generator vs exact map (generator_coord_error)
  PixelErrorStats pixel;  ///< bit-accurate datapath vs the f64 reference
  int lut_word_bits = 0;
  int line_rows = 0, latency_rows = 0;
  std::int64_t map_bits = 0;  ///< generator_cost(...).map_bits
  int bram18 = 0;             ///< generator + line buffer (mono8)
  int dsp48 = 0;              ///< generator + bilinear datapath (mono8)
  bool ran = false;           ///< false: the point failed (see failure)
  bool meets = false;         ///< ran and within every bound given
  std::string failure;
};

struct SweepRequest {
  GenerateRequest generate;  ///< source, geometry, mode and fit options (precision not used)
  std::optional<BitRange> coord_frac;   ///< F (default 11)
  std::optional<BitRange> weight_bits;  ///< B (default B = F)
  std::optional<BitRange> coef_bits;    ///< the mode's coefficient fraction (default: the mode's)
  std::optional<double> max_coord_error, max_pixel_error;
  std::uint32_t image_seed = 1;  ///< vector_test_image seed of the mono8 test frame
  int threads = 0;               ///< points run in parallel; 0 = std::thread::hardware_concurrency
  /// Called once per point in grid order (done of total), from the worker that completed the
  /// prefix; calls never overlap.
  std::function<void(std::size_t done, std::size_t total, const SweepPoint& point)> progress;
};

struct SweepResult {
  CoordMode mode = CoordMode::kLut;
  int src_width = 0, src_height = 0, out_width = 0, out_height = 0;
  std::string swept;  ///< "coord_frac", "weight_bits", "coef_bits" or "formats" (several)
  std::vector<SweepPoint> points;
  int cheapest = -1;  ///< index into points; -1 when none meets the bounds
  std::optional<double> max_coord_error, max_pixel_error;
  std::string verdict;  ///< one sentence: the cheapest format, or why none qualifies
  nlohmann::json source;
};

/// Runs the sweep. The grid is the product of the given ranges (B > F skipped); every point must
/// be a format the hardware templates accept (check_fast_generator_format), else
/// ldc::Error(kUsage) naming it. Formats are runtime values: the generators
/// (host/hw/fast_generators.h) and the pixel datapath (FastEngine) are the bit-exact fast ones,
/// so no format needs a compiled instantiation. The fit (poly, radial, mesh) runs once; each point
/// quantizes it to its format and runs the generator and the datapath. The result does not
/// depend on `threads`.
/// "Cheapest" = fewest map bits, then DSP48s, then block RAMs, then F + B.
SweepResult run_sweep(const SweepRequest& request);

std::string sweep_csv(const SweepResult& result);
nlohmann::json sweep_json(const SweepResult& result);
/// Error against word length: max coordinate error (px) and max pixel error (grey levels) on a
/// log scale, bounds dashed.
cv::Mat sweep_plot(const SweepResult& result);
/// DIR/sweep.csv, DIR/sweep.json, DIR/sweep.png (atomic).
void write_sweep(const SweepResult& result, const std::string& out_dir);

}  // namespace ldc

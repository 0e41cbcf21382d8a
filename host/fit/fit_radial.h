// SPDX-License-Identifier: Apache-2.0
// Fitter of the radial-table generator (--mode radial): table entries, tangential terms and
// offsets by least squares with Lawson minimax refinement, then quantization and the bit-accurate
// error of the quantized evaluator.
#pragma once

#include <limits>
#include <vector>

#include "host/fit/fit_common.h"
#include "host/fit/fit_poly.h"
#include "host/hw/coord_modes.h"
#include "host/lens/dense_map.h"
#include "host/lens/lens_model.h"

namespace ldc {

struct RadialFitOptions {
  bool tangential = true;       ///< fit q1, q2 (else they are 0)
  int minimax_iterations = 40;  ///< Lawson iterations after least squares
};

/// The fitted table evaluator before quantization. theta = [T0..T_K, (q1, q2,) ox, oy].
struct RadialModel {
  RadialSetup setup;
  bool tangential = true;
  std::vector<double> theta;
  std::vector<double> weights;
  std::vector<RowPair> rows;
  std::vector<double> regularizer;
  double fit_max = 0, fit_mean = 0;
  int iterations = 0, best_iteration = 0;
};

/// Fits the table (kEntries values at s = k / 2^kTableLog2 over s in [0, 1], linear
/// interpolation, exactly the hardware's) to `exact` over the used pixels. A weak second-difference
/// penalty keeps entries no pixel reaches defined (it extrapolates them smoothly).
RadialModel fit_radial_model(const DenseMap& exact, const CameraMatrix& in_cam,
                             const CameraMatrix& out_cam, int src_w, int src_h,
                             const RadialFitOptions& options);

/// Rounds the entries to Q{kTableIntBits}.{fmt.coef_frac_bits}, re-solves and rounds q1, q2, ox,
/// oy, runs the bit-accurate generator and measures it. ldc::Error(kBound) with the achieved error
/// when the max coordinate error exceeds `max_coord_error`.
RadialFit quantize_radial(const RadialModel& model, const DenseMap& exact, const GenFormat& fmt,
                          double max_coord_error = std::numeric_limits<double>::infinity());

}  // namespace ldc

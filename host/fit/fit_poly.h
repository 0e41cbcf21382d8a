// SPDX-License-Identifier: Apache-2.0
// Fitter of the polynomial generator (--mode poly): least squares, Lawson minimax refinement,
// register quantization with re-solving, and the bit-accurate error of the quantized evaluator.
#pragma once

#include <limits>
#include <vector>

#include "hls/ldc_config.h"
#include "host/fit/fit_common.h"
#include "host/hw/coord_modes.h"
#include "host/lens/dense_map.h"
#include "host/lens/lens_model.h"

namespace ldc {

struct PolyFitOptions {
  int degree = hw::PolyFormatDefault::kMaxDegree;  ///< 1..kMaxDegree
  bool tangential = true;                          ///< fit q1, q2 (else they are 0)
  int minimax_iterations = 40;                     ///< Lawson iterations after least squares
};

/// The fitted evaluator before quantization. theta = [c0..c_degree, (q1, q2,) ox, oy].
struct PolyModel {
  RadialSetup setup;
  int degree = 0;
  bool tangential = true;
  std::vector<double> theta;
  std::vector<double> weights;  ///< Lawson weights of the kept iterate
  std::vector<RowPair> rows;    ///< the fit's observation rows
  double fit_max = 0, fit_mean = 0;
  int iterations = 0, best_iteration = 0;
};

/// Fits P(s), the tangential terms and the offsets to `exact` over the pixels whose exact source
/// touches the source (the normalization of radial_setup). ldc::Error(kUsage) for a degree
/// outside 1..kMaxDegree.
PolyModel fit_poly_model(const DenseMap& exact, const CameraMatrix& in_cam,
                         const CameraMatrix& out_cam, int src_w, int src_h,
                         const PolyFitOptions& options);

/// A quantized radial evaluator (poly or radial), its bit-accurate LUT and report.
struct RadialFit {
  RadialParams params;
  QuantizedLut lut;
  FitReport report;
};

/// Quantizes the model to the registers of `fmt` (highest coefficient first, re-solving the
/// unknowns not yet fixed after each one), runs the bit-accurate generator and measures it against
/// `exact`. ldc::Error(kBound) with the achieved error when the max coordinate error exceeds
/// `max_coord_error`.
RadialFit quantize_poly(const PolyModel& model, const DenseMap& exact, const GenFormat& fmt,
                        double max_coord_error = std::numeric_limits<double>::infinity());

}  // namespace ldc

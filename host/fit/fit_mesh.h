// SPDX-License-Identifier: Apache-2.0
// Fitter of the mesh generator (--mode mesh): node offsets chosen to minimise the interpolated
// error across each cell (sparse least squares, then Lawson minimax refinement), or sampled at the
// nodes as a baseline; quantization and the bit-accurate error of the quantized mesh.
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "host/fit/fit_common.h"
#include "host/hw/coord_modes.h"
#include "host/lens/dense_map.h"

namespace ldc {

struct MeshFitOptions {
  int log2_spacing = 4;  ///< nodes every 2^m output pixels, m in [kMeshMinLog2, kMeshMaxLog2]
  bool fitted = true;    ///< false: node = exact offset at the node (the sampled baseline)
  int minimax_iterations = 12;  ///< Lawson iterations after least squares
  /// The exact map at any output position (nodes beyond the last pixel); optional: without it
  /// such nodes are extrapolated linearly from the frame's edge.
  std::function<bool(double u, double v, double* x, double* y)> exact_at;
};

/// Node offsets (source - output position, px) before quantization, row-major.
struct MeshModel {
  MeshParams base;  ///< sizes, log2_spacing, cols, rows (dx, dy empty)
  std::vector<double> dx, dy;
  double fit_max = 0, fit_mean = 0;  ///< interpolated unquantized mesh on the used pixels
  std::size_t used_pixels = 0, samples = 0;
  int iterations = 0, best_iteration = 0;
};

/// Fits (or samples) the mesh. The fit uses every output pixel whose exact source lies within one
/// cell of the touch region (so cells that straddle the source's edge are fitted whole); a weak
/// membrane penalty and a weaker pull towards the sampled value keep nodes without data defined.
/// ldc::Error(kUsage) for a spacing outside [kMeshMinLog2, kMeshMaxLog2].
MeshModel fit_mesh_model(const DenseMap& exact, int src_w, int src_h,
                         const MeshFitOptions& options);

struct MeshFit {
  MeshParams params;
  QuantizedLut lut;
  FitReport report;
};

/// Rounds the nodes to Q{kOffsetIntBits}.{fmt.coef_frac_bits}, runs the bit-accurate generator
/// and measures it. ldc::Error(kBound) with the achieved error when the max coordinate error
/// exceeds `max_coord_error`.
MeshFit quantize_mesh(const MeshModel& model, const DenseMap& exact, const GenFormat& fmt,
                      double max_coord_error = std::numeric_limits<double>::infinity());

}  // namespace ldc

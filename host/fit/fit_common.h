// SPDX-License-Identifier: Apache-2.0
// Shared pieces of the coefficient fitters: the region the output uses, the radial evaluators'
// normalization (quantized exactly as the registers hold it), and weighted least squares with
// Lawson's minimax refinement.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "host/hw/coord_modes.h"
#include "host/lens/dense_map.h"
#include "host/lens/lens_model.h"

namespace ldc {

/// True iff the exact source position of a pixel touches the source: some tap of its 2x2 window
/// lies inside, i.e. (x, y) in [-1, W) x [-1, H). The fitters fit exactly these pixels.
bool touches_source(double x, double y, int src_w, int src_h);

/// What every fit reports. Errors are Euclidean source-pixel distances.
struct FitReport {
  double fit_max = 0, fit_mean = 0;  ///< the unquantized evaluator on the fit samples
  GenCoordError quantized;           ///< the bit-accurate generator against the exact map
  std::size_t used_pixels = 0;       ///< output pixels whose exact source touches the source
  std::size_t samples = 0;           ///< pixels in the fit
  int iterations = 0;                ///< Lawson iterations run
  int best_iteration = 0;            ///< the one kept (0 = plain least squares)
  std::vector<std::string> notes;    ///< saturated coefficients and other warnings
};

/// The message of a bound failure (shared by the fitters): mode, bound, achieved max/mean, where.
std::string bound_failure_message(const std::string& what, double bound, const FitReport& report,
                                  const std::string& advice);

/// The radial evaluators' output->normalized mapping, quantized as the registers hold it, and the
/// fit samples in normalized coordinates.
struct RadialSetup {
  RadialParams base;  ///< sizes, cu, cv, gx, gy, shx, shy, s_limit, fx, fy filled in
  RadialWidths widths;
  double cu = 0, cv = 0;            ///< centre (register values), output px
  double lam_x = 0, lam_y = 0;      ///< X = (u - cu) lam_x exactly (gain * 2^-shift)
  double scale_x = 0, scale_y = 0;  ///< Fx, Fy register values
  double s_max = 0;                 ///< largest s of a used pixel
  double in_cx = 0, in_cy = 0;      ///< input principal point (start of ox, oy)
  std::size_t used_pixels = 0;
  struct Sample {
    double X, Y, s, ex, ey;
  };
  std::vector<Sample> samples;
};

/// Normalization for a radial evaluator centred on the output camera's principal point:
/// rho = the largest normalized radius of a used pixel (times 1 + 1e-3), X = (u - cu) / (rho fx'),
/// so s <= 1 over the used region; Fx = fx / (lam_x fx'). `in_cam` is the input camera of the
/// lens (brown/fisheye) or {1, 1, xcenter, ycenter} (radial). Throws ldc::Error(kModel) when no
/// output pixel touches the source or a register would overflow. Samples: every used pixel for
/// up to `max_samples`, else a regular subgrid plus every used pixel on the edge of the region.
RadialSetup radial_setup(const DenseMap& exact, const CameraMatrix& in_cam,
                         const CameraMatrix& out_cam, int src_w, int src_h,
                         const RadialWidths& widths, std::size_t max_samples = 150000);

/// The input camera used by the affine step of a lens: camera for brown/fisheye, (1, 1, centre)
/// for the radial model (whose "normalized" units are pixels).
CameraMatrix evaluator_input_camera(const LensModel& lens);

/// Round half up of v * 2^frac into a signed `bits`-bit field, saturating; `saturated` is set
/// when the value did not fit.
std::int64_t quantize_signed(double v, int frac, int bits, bool* saturated);
std::int64_t quantize_unsigned(double v, int frac, int bits, bool* saturated);

/// A sparse observation row: sum_k val[k] * theta[idx[k]] ~ target.
struct SparseRow {
  static constexpr int kMax = 12;
  int n = 0;
  int idx[kMax] = {};
  double val[kMax] = {};
  double target = 0;
  void add(int i, double v) {
    idx[n] = i;
    val[n] = v;
    ++n;
  }
  double eval(const std::vector<double>& theta) const {
    double s = 0;
    for (int k = 0; k < n; ++k) s += val[k] * theta[static_cast<std::size_t>(idx[k])];
    return s;
  }
};

/// One sample: its x row and y row (the residual is the Euclidean norm of the pair).
struct RowPair {
  SparseRow x, y;
};

/// Weighted least squares over `rows` (dense normal equations, n unknowns), plus
/// `regularizer` (n x n, row-major, may be empty) added to the normal matrix, then Lawson's
/// iteratively reweighted refinement towards the minimax residual. Unknowns listed in `fixed`
/// keep the values given in `theta_fixed`. Returns the iterate with the smallest max residual;
/// `weights` (if given) receives its per-sample weights.
struct LawsonResult {
  std::vector<double> theta;
  double max_residual = 0, mean_residual = 0;
  int iterations = 0, best_iteration = 0;
};
LawsonResult lawson_fit(int n, const std::vector<RowPair>& rows,
                        const std::vector<double>& regularizer, int iterations,
                        const std::vector<int>& fixed = {},
                        const std::vector<double>& theta_fixed = {},
                        const std::vector<double>* start_weights = nullptr,
                        std::vector<double>* weights = nullptr);

}  // namespace ldc

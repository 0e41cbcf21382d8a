// SPDX-License-Identifier: Apache-2.0
// Radial (discorpy) model conversion between the backward and the forward direction.
#include "calib/model_convert.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "host/util/error.h"

namespace ldc {
namespace {

constexpr int kFitSamples = 2000;
constexpr double kTableStepPx = 0.05;

/// r * sum k_i r^i.
double radial_times_poly(const std::vector<double>& k, double r) {
  double acc = 0;
  for (std::size_t i = k.size(); i-- > 0;) acc = acc * r + k[i];
  return r * acc;
}

/// Smallest r in [0, inf) with f(r) = target for an increasing f (bracket by doubling, then
/// bisection to double precision). Returns NaN if no bracket is found.
template <typename F>
double solve_increasing(F f, double target) {
  if (target <= 0) return 0;
  double lo = 0, hi = std::max(1.0, target);
  for (int i = 0; f(hi) < target; ++i) {
    if (i > 60) return std::nan("");
    lo = hi;
    hi *= 2;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Least squares: target_j ~= sum_i c_i * r_j^(i+1), solved in r / scale for conditioning.
std::vector<double> fit_radial(const std::vector<double>& r, const std::vector<double>& target,
                               int num_coef) {
  const double scale = *std::max_element(r.begin(), r.end());
  const Eigen::Index n = static_cast<Eigen::Index>(r.size());
  Eigen::MatrixXd a(n, num_coef);
  Eigen::VectorXd b(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double t = r[static_cast<std::size_t>(j)] / scale;
    double p = t;
    for (int i = 0; i < num_coef; ++i) {
      a(j, i) = p;
      p *= t;
    }
    b(j) = target[static_cast<std::size_t>(j)] / scale;
  }
  // Column-pivoting QR: the scaled Vandermonde columns are well conditioned, and an SVD solver
  // costs minutes of compile time under the sanitizers for no accuracy this fit can use.
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  std::vector<double> k(static_cast<std::size_t>(num_coef));
  for (int i = 0; i < num_coef; ++i) k[static_cast<std::size_t>(i)] = c(i) / std::pow(scale, i);
  return k;
}

/// Distorted radius of the backward map of `lens` at undistorted radius r (along +x).
bool map_radius(const LensModel& lens, double r, double* rd) {
  double sx = 0, sy = 0;
  if (!distort_point(lens, r, 0.0, &sx, &sy) || !std::isfinite(sx)) return false;
  *rd = sx - lens.xcenter;
  return true;
}

}  // namespace

ConversionResult convert_radial_direction(const LensModel& lens, int num_coef, int width,
                                          int height) {
  if (lens.kind != LensKind::kRadial)
    throw Error(
        "model conversion: only radial (discorpy) models have a forward and a backward "
        "form; this lens is " +
            lens_kind_name(lens.kind),
        Error::kUsage);
  if (num_coef < 1 || num_coef > 12)
    throw Error("model conversion: number of coefficients must be in 1..12 (got " +
                    std::to_string(num_coef) + ")",
                Error::kUsage);
  if (lens.radial.empty())
    throw Error("model conversion: the radial model has no coefficients", Error::kUsage);
  if (width <= 0) width = lens.image_width;
  if (height <= 0) height = lens.image_height;
  if (width <= 0 || height <= 0)
    throw Error("model conversion: the image size is unknown (the lens file has none; give it)",
                Error::kUsage);

  // Farthest output / source pixel centre from the centre of distortion.
  double r_img = 0;
  for (double x : {0.0, width - 1.0})
    for (double y : {0.0, height - 1.0})
      r_img = std::max(r_img, std::hypot(x - lens.xcenter, y - lens.ycenter));

  if (!(r_img > 0))
    throw Error("model conversion: the image is a single pixel at the centre of distortion",
                Error::kUsage);
  const bool backward = lens.direction == MapDirection::kUndistortedToDistorted;
  const std::vector<double>& k = lens.radial;
  auto formula = [&](double r) { return radial_times_poly(k, r); };
  // Undistorted radius needed: the output corners and the source corners mapped to r_u.
  const double ru_of_img = backward ? solve_increasing(formula, r_img) : formula(r_img);
  if (!std::isfinite(ru_of_img) || ru_of_img < 0)
    throw Error("model conversion: the model does not reach the image corners (" +
                    describe_lens(lens) + ")",
                Error::kModel);
  const double ru_max = std::max(r_img, ru_of_img);
  const MonotonicCheck mono = check_monotonic(lens, ru_max);
  if (!mono.ok)
    throw Error("model conversion: the model is not one-to-one up to the undistorted radius " +
                    std::to_string(ru_max) + " px the image needs: " + mono.detail,
                Error::kModel);

  // Exact (r_u, r_d) pairs, uniformly spaced in the model's own variable.
  std::vector<double> ru(kFitSamples + 1), rd(kFitSamples + 1);
  const double var_max = backward ? ru_max : solve_increasing(formula, ru_max);
  if (!std::isfinite(var_max))
    throw Error("model conversion: the forward model never reaches the undistorted radius " +
                    std::to_string(ru_max) + " px the image needs (" + describe_lens(lens) + ")",
                Error::kModel);
  for (int i = 0; i <= kFitSamples; ++i) {
    const double r = var_max * i / kFitSamples;
    const std::size_t j = static_cast<std::size_t>(i);
    if (backward) {
      ru[j] = r;
      rd[j] = formula(r);
    } else {
      rd[j] = r;
      ru[j] = formula(r);
    }
  }

  ConversionResult out;
  out.model = lens;
  out.model.image_width = width;
  out.model.image_height = height;
  out.model.direction =
      backward ? MapDirection::kDistortedToUndistorted : MapDirection::kUndistortedToDistorted;
  out.model.radial = backward ? fit_radial(rd, ru, num_coef) : fit_radial(ru, rd, num_coef);

  // Backward-map difference as a function of the output radius, then over every output pixel.
  const std::size_t table_n = static_cast<std::size_t>(std::ceil(r_img / kTableStepPx)) + 2;
  std::vector<double> table(table_n);
  for (std::size_t i = 0; i < table_n; ++i) {
    const double r = static_cast<double>(i) * kTableStepPx;
    double a = 0, b = 0;
    if (!map_radius(lens, r, &a) || !map_radius(out.model, r, &b))
      throw Error("model conversion: the " +
                      std::string(backward ? "converted forward" : "original forward") +
                      " model cannot be inverted at radius " + std::to_string(r) +
                      " px (try another number of coefficients)",
                  Error::kModel);
    table[i] = std::abs(a - b);
  }
  double max_err = 0, sum_sq = 0;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double t = std::hypot(u - lens.xcenter, v - lens.ycenter) / kTableStepPx;
      const std::size_t i = std::min(static_cast<std::size_t>(t), table_n - 2);
      const double f = t - static_cast<double>(i);
      const double e = table[i] + f * (table[i + 1] - table[i]);
      max_err = std::max(max_err, e);
      sum_sq += e * e;
    }
  }
  for (std::size_t i = 0; i < table_n; ++i)
    if (static_cast<double>(i) * kTableStepPx <= r_img) max_err = std::max(max_err, table[i]);
  out.max_map_error_px = max_err;
  out.rms_map_error_px = std::sqrt(sum_sq / (static_cast<double>(width) * height));

  out.model.provenance = {
      {"tool", "ldc model conversion (convert_radial_direction)"},
      {"converted_from",
       {{"direction", map_direction_name(lens.direction)},
        {"radial", lens.radial},
        {"provenance", lens.provenance}}},
      {"conversion",
       {{"num_coef", num_coef},
        {"samples", kFitSamples + 1},
        {"fit_max_undistorted_radius_px", ru_max},
        {"image_width", width},
        {"image_height", height},
        {"max_map_error_px", out.max_map_error_px},
        {"rms_map_error_px", out.rms_map_error_px}}},
  };
  return out;
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Used region, radial normalization with register-exact quantization, Lawson minimax LS.
#include "host/fit/fit_common.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "host/util/error.h"

namespace ldc {

bool touches_source(double x, double y, int src_w, int src_h) {
  return x >= -1 && x < src_w && y >= -1 && y < src_h;
}

CameraMatrix evaluator_input_camera(const LensModel& lens) {
  if (lens.kind == LensKind::kRadial) return CameraMatrix{1, 1, lens.xcenter, lens.ycenter};
  return lens.camera;
}

std::int64_t quantize_signed(double v, int frac, int bits, bool* saturated) {
  const double lo = -std::ldexp(1.0, bits - 1), hi = std::ldexp(1.0, bits - 1) - 1;
  const double r = std::floor(std::ldexp(v, frac) + 0.5);
  const bool sat = !(r >= lo && r <= hi);
  if (saturated != nullptr) *saturated = sat;
  return static_cast<std::int64_t>(sat ? (r > 0 ? hi : lo) : r);
}

std::int64_t quantize_unsigned(double v, int frac, int bits, bool* saturated) {
  const double hi = std::ldexp(1.0, bits) - 1;
  const double r = std::floor(std::ldexp(v, frac) + 0.5);
  const bool sat = !(r >= 0 && r <= hi);
  if (saturated != nullptr) *saturated = sat;
  return static_cast<std::int64_t>(sat ? (r > 0 ? hi : 0) : r);
}

namespace {

std::string fmt_px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// Gain mantissa (UQ1.{G-1}) and shift with gain * 2^-shift ~ 1 / rho_px.
void normalization(double rho_px, const RadialWidths& w, const char* axis, std::int64_t* gain_raw,
                   int* shift, double* lambda) {
  int sh = static_cast<int>(std::ceil(std::log2(rho_px)));
  if (sh < 0) sh = 0;
  if (sh > w.max_shift)
    throw Error(std::string("normalization radius ") + std::to_string(rho_px) + " px along " +
                    axis + " needs a shift above the " + std::to_string(w.max_shift) +
                    " the shift register holds (hls/ldc_config.h kShiftBits)",
                Error::kModel);
  const double g = std::ldexp(1.0, sh) / rho_px;
  bool sat = false;
  *gain_raw = quantize_unsigned(g, w.gain_bits - 1, w.gain_bits, &sat);
  if (sat)
    throw Error(std::string("normalization radius ") + std::to_string(rho_px) + " px along " +
                    axis + " is below the smallest the UQ1." + std::to_string(w.gain_bits - 1) +
                    " gain holds (0.5 px)",
                Error::kModel);
  *shift = sh;
  *lambda = std::ldexp(static_cast<double>(*gain_raw), -(w.gain_bits - 1) - sh);
}

}  // namespace

std::string bound_failure_message(const std::string& what, double bound, const FitReport& r,
                                  const std::string& advice) {
  return what + " cannot meet the coordinate error bound " + fmt_px(bound) +
         " px: the quantized evaluator's max error against the exact map is " +
         fmt_px(r.quantized.stats.max) + " px (mean " + fmt_px(r.quantized.stats.mean) +
         " px, at output pixel (" + std::to_string(r.quantized.stats.worst_u) + ", " +
         std::to_string(r.quantized.stats.worst_v) + "), over " +
         std::to_string(r.quantized.stats.count) + " pixels; unquantized fit max " +
         fmt_px(r.fit_max) + " px)" + (advice.empty() ? "" : "; " + advice);
}

RadialSetup radial_setup(const DenseMap& exact, const CameraMatrix& in_cam,
                         const CameraMatrix& out_cam, int src_w, int src_h,
                         const RadialWidths& widths, std::size_t max_samples) {
  RadialSetup st;
  st.widths = widths;
  const int ow = exact.width, oh = exact.height;
  std::vector<std::uint8_t> used(exact.x.size(), 0);
  double rn_max = 0;
  for (int v = 0; v < oh; ++v)
    for (int u = 0; u < ow; ++u) {
      const std::size_t i = exact.index(u, v);
      if (!exact.valid(i) || !touches_source(exact.x[i], exact.y[i], src_w, src_h)) continue;
      used[i] = 1;
      ++st.used_pixels;
      rn_max = std::max(rn_max,
                        std::hypot((u - out_cam.cx) / out_cam.fx, (v - out_cam.cy) / out_cam.fy));
    }
  if (st.used_pixels == 0)
    throw Error("no output pixel maps onto the " + std::to_string(src_w) + "x" +
                    std::to_string(src_h) + " source: nothing to fit",
                Error::kModel);
  const double rho = std::max(rn_max * (1 + 1e-3), 1.0 / std::min(out_cam.fx, out_cam.fy));

  RadialParams& p = st.base;
  p.out_width = ow;
  p.out_height = oh;
  p.in_width = src_w;
  p.in_height = src_h;
  bool sat_x = false, sat_y = false;
  const int centre_bits = widths.centre_int + widths.centre_frac;
  p.cu = quantize_signed(out_cam.cx, widths.centre_frac, centre_bits, &sat_x);
  p.cv = quantize_signed(out_cam.cy, widths.centre_frac, centre_bits, &sat_y);
  if (sat_x || sat_y)
    throw Error("output principal point (" + std::to_string(out_cam.cx) + ", " +
                    std::to_string(out_cam.cy) + ") does not fit the Q" +
                    std::to_string(widths.centre_int) + "." + std::to_string(widths.centre_frac) +
                    " centre registers",
                Error::kModel);
  st.cu = std::ldexp(static_cast<double>(p.cu), -widths.centre_frac);
  st.cv = std::ldexp(static_cast<double>(p.cv), -widths.centre_frac);
  normalization(rho * out_cam.fx, widths, "x", &p.gx, &p.shx, &st.lam_x);
  normalization(rho * out_cam.fy, widths, "y", &p.gy, &p.shy, &st.lam_y);

  const int scale_bits = widths.scale_int + widths.scale_frac;
  p.fx =
      quantize_unsigned(in_cam.fx / (st.lam_x * out_cam.fx), widths.scale_frac, scale_bits, &sat_x);
  p.fy =
      quantize_unsigned(in_cam.fy / (st.lam_y * out_cam.fy), widths.scale_frac, scale_bits, &sat_y);
  if (sat_x || sat_y)
    throw Error("affine scale (source px per normalized unit) exceeds the UQ" +
                    std::to_string(widths.scale_int) + "." + std::to_string(widths.scale_frac) +
                    " scale registers",
                Error::kModel);
  st.scale_x = std::ldexp(static_cast<double>(p.fx), -widths.scale_frac);
  st.scale_y = std::ldexp(static_cast<double>(p.fy), -widths.scale_frac);
  st.in_cx = in_cam.cx;
  st.in_cy = in_cam.cy;

  // Samples: all used pixels, or a subgrid plus the edge of the used region.
  const std::size_t stride =
      st.used_pixels <= max_samples
          ? 1
          : static_cast<std::size_t>(std::ceil(
                std::sqrt(static_cast<double>(st.used_pixels) / static_cast<double>(max_samples))));
  auto is_used = [&](int u, int v) {
    return u >= 0 && v >= 0 && u < ow && v < oh && used[exact.index(u, v)] != 0;
  };
  for (int v = 0; v < oh; ++v)
    for (int u = 0; u < ow; ++u) {
      if (!is_used(u, v)) continue;
      const std::size_t i = exact.index(u, v);
      const double X = (u - st.cu) * st.lam_x, Y = (v - st.cv) * st.lam_y;
      const double s = X * X + Y * Y;
      st.s_max = std::max(st.s_max, s);
      const bool grid =
          static_cast<std::size_t>(u) % stride == 0 && static_cast<std::size_t>(v) % stride == 0;
      const bool edge =
          !is_used(u - 1, v) || !is_used(u + 1, v) || !is_used(u, v - 1) || !is_used(u, v + 1);
      if (grid || edge) st.samples.push_back(RadialSetup::Sample{X, Y, s, exact.x[i], exact.y[i]});
    }
  // s_limit: the largest used s plus two LSBs of margin for the hardware's rounding of s.
  const int s_bits = widths.s_int + widths.s_frac;
  p.s_limit = static_cast<std::int64_t>(std::ceil(std::ldexp(st.s_max, widths.s_frac))) + 2;
  p.s_limit = std::min<std::int64_t>(p.s_limit, (std::int64_t{1} << s_bits) - 1);
  return st;
}

LawsonResult lawson_fit(int n, const std::vector<RowPair>& rows,
                        const std::vector<double>& regularizer, int iterations,
                        const std::vector<int>& fixed, const std::vector<double>& theta_fixed,
                        const std::vector<double>* start_weights, std::vector<double>* weights) {
  const std::size_t un = static_cast<std::size_t>(n);
  std::vector<int> slot(un, -1);
  std::vector<double> theta(un, 0.0);
  std::vector<char> is_fixed(un, 0);
  for (int f : fixed) is_fixed[static_cast<std::size_t>(f)] = 1;
  if (!theta_fixed.empty())
    for (int f : fixed)
      theta[static_cast<std::size_t>(f)] = theta_fixed[static_cast<std::size_t>(f)];
  int nf = 0;
  for (std::size_t k = 0; k < un; ++k)
    if (!is_fixed[k]) slot[k] = nf++;
  LawsonResult best;
  best.max_residual = std::numeric_limits<double>::infinity();
  if (rows.empty()) throw Error("internal: least-squares fit without samples");
  std::vector<double> w = start_weights ? *start_weights : std::vector<double>(rows.size(), 1.0);
  std::vector<double> best_w = w;
  std::vector<double> resid(rows.size());
  int stale = 0;
  for (int it = 0; it <= iterations; ++it) {
    Eigen::MatrixXd nm = Eigen::MatrixXd::Zero(nf, nf);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
    auto accumulate = [&](const SparseRow& r, double weight) {
      double t = r.target;
      for (int a = 0; a < r.n; ++a)
        if (is_fixed[static_cast<std::size_t>(r.idx[a])])
          t -= r.val[a] * theta[static_cast<std::size_t>(r.idx[a])];
      for (int a = 0; a < r.n; ++a) {
        const int ia = slot[static_cast<std::size_t>(r.idx[a])];
        if (ia < 0) continue;
        rhs(ia) += weight * r.val[a] * t;
        for (int b = 0; b < r.n; ++b) {
          const int ib = slot[static_cast<std::size_t>(r.idx[b])];
          if (ib >= 0) nm(ia, ib) += weight * r.val[a] * r.val[b];
        }
      }
    };
    for (std::size_t i = 0; i < rows.size(); ++i) {
      accumulate(rows[i].x, w[i]);
      accumulate(rows[i].y, w[i]);
    }
    if (!regularizer.empty()) {
      for (std::size_t a = 0; a < un; ++a) {
        for (std::size_t b = 0; b < un; ++b) {
          const double r = regularizer[a * un + b];
          if (r == 0) continue;
          if (slot[a] >= 0 && slot[b] >= 0)
            nm(slot[a], slot[b]) += r;
          else if (slot[a] >= 0)
            rhs(slot[a]) -= r * theta[b];
        }
      }
    }
    // Jacobi scaling, then LDLT.
    Eigen::VectorXd d(nf);
    for (int k = 0; k < nf; ++k) d(k) = nm(k, k) > 0 ? 1.0 / std::sqrt(nm(k, k)) : 1.0;
    const Eigen::MatrixXd sm = d.asDiagonal() * nm * d.asDiagonal();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(sm);
    if (ldlt.info() != Eigen::Success) throw Error("internal: least-squares system is singular");
    const Eigen::VectorXd y = ldlt.solve(d.asDiagonal() * rhs);
    for (std::size_t k = 0; k < un; ++k)
      if (slot[k] >= 0) theta[k] = d(slot[k]) * y(slot[k]);

    double mx = 0, sum = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      resid[i] = std::hypot(rows[i].x.eval(theta) - rows[i].x.target,
                            rows[i].y.eval(theta) - rows[i].y.target);
      mx = std::max(mx, resid[i]);
      sum += resid[i];
    }
    if (mx < best.max_residual) {
      stale = mx < best.max_residual * (1 - 1e-6) ? 0 : stale + 1;
      best.theta = theta;
      best.max_residual = mx;
      best.mean_residual = sum / static_cast<double>(rows.size());
      best.best_iteration = it;
      best_w = w;
    } else {
      ++stale;
    }
    best.iterations = it;
    if (stale >= 8 || mx == 0) break;
    // Lawson: w <- w r / sum(w r), kept at mean 1 with a floor.
    double wsum = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) wsum += w[i] * resid[i];
    if (!(wsum > 0)) break;
    const double scale = static_cast<double>(rows.size()) / wsum;
    for (std::size_t i = 0; i < rows.size(); ++i) w[i] = std::max(w[i] * resid[i] * scale, 1e-12);
  }
  if (weights != nullptr) *weights = best_w;
  return best;
}

}  // namespace ldc

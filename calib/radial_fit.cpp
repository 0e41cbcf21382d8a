// SPDX-License-Identifier: Apache-2.0
// Radial model fitting (Vo et al. 2015): backward/forward polynomial for a given centre, the
// corrected lines and their residuals, monotonicity.
#include "calib/radial_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <sstream>

#include "calib/polyfit.h"
#include "host/util/error.h"

namespace ldc {

double distort_radius(const std::vector<double>& backward, double r_u) {
  double f = 0;
  for (auto it = backward.rbegin(); it != backward.rend(); ++it) f = f * r_u + *it;
  return r_u * f;
}

double distort_radius_slope(const std::vector<double>& backward, double r_u) {
  double d = 0;
  for (std::size_t i = backward.size(); i-- > 0;)
    d = d * r_u + static_cast<double>(i + 1) * backward[i];
  return d;
}

bool undistort_radius(const std::vector<double>& backward, double r_d, double* r_u) {
  if (r_d <= 0) {
    *r_u = 0;
    return true;
  }
  double r = r_d;
  for (int it = 0; it < 60; ++it) {
    const double g = distort_radius(backward, r) - r_d;
    const double d = distort_radius_slope(backward, r);
    if (!(d > 0)) return false;
    const double next = r - g / d;
    if (!(next > 0)) return false;
    const bool done = std::abs(next - r) <= 1e-12 * (1.0 + r_d);
    r = next;
    if (done) break;
  }
  if (!(std::abs(distort_radius(backward, r) - r_d) <= 1e-7 * (1.0 + r_d))) return false;
  *r_u = r;
  return true;
}

bool undistort_point(const VoRadialModel& model, const cv::Point2d& distorted,
                     cv::Point2d* undistorted) {
  const cv::Point2d v = distorted - model.center;
  const double r_d = std::hypot(v.x, v.y);
  if (r_d == 0) {
    *undistorted = model.center;
    return true;
  }
  double r_u = 0;
  if (!undistort_radius(model.backward, r_d, &r_u)) return false;
  *undistorted = model.center + v * (r_u / r_d);
  return true;
}

std::vector<Parabola> fit_parabolas(const std::vector<GridLine>& lines, bool horizontal,
                                    const cv::Point2d& origin) {
  std::vector<Parabola> out;
  out.reserve(lines.size());
  for (const auto& l : lines) out.push_back(fit_parabola(l.points, horizontal, origin));
  return out;
}

namespace {

// Family data relative to the centre.
struct Family {
  bool horizontal = true;
  const std::vector<GridLine>* lines = nullptr;
};

// Ideal lines from the distorted lines (Vo et al.): intercepts equally spaced with the spacing
// and zero crossing of the central lines' intercepts; slopes from the zero-curvature slope (and,
// with perspective, its linear trend with the intercept).
std::vector<IdealLine> initial_ideal_lines(const Family& f, const cv::Point2d& center,
                                           bool perspective) {
  const std::vector<Parabola> par = fit_parabolas(*f.lines, f.horizontal, center);
  const std::size_t n = par.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return std::abs(par[i].c) < std::abs(par[j].c); });
  const std::size_t nc = std::min(n, std::clamp<std::size_t>(n / 4, 5, 15));
  const double jref = (*f.lines)[order[0]].index;
  std::vector<double> j, c;
  for (std::size_t k = 0; k < nc; ++k) {
    j.push_back((*f.lines)[order[k]].index - jref);
    c.push_back(par[order[k]].c);
  }
  const std::vector<double> lin = polyfit(j, c, {}, 1);
  const std::vector<double> poly = nc >= 6 ? polyfit(j, c, {}, 3) : lin;
  double j0 = -lin[0] / lin[1];
  for (int it = 0; it < 20; ++it) {
    const double d = polyder(poly, j0);
    if (!(std::abs(d) > 0)) break;
    const double step = polyval(poly, j0) / d;
    j0 -= step;
    if (std::abs(step) < 1e-12) break;
  }
  const double spacing = polyder(poly, j0);
  if (!std::isfinite(spacing) || std::abs(spacing) <= 0 || !std::isfinite(j0)) {
    throw Error(std::string("radial fit: cannot estimate the spacing of the ") +
                    family_name(f.horizontal) + " lines near the centre",
                Error::kModel);
  }
  std::vector<double> call, ball;
  for (const auto& q : par) {
    call.push_back(q.c);
    ball.push_back(q.b);
  }
  const std::vector<double> fb = polyfit(call, ball, {}, n >= 4 ? 2 : 0);
  std::vector<IdealLine> out;
  for (std::size_t i = 0; i < n; ++i) {
    IdealLine l;
    l.index = (*f.lines)[i].index;
    l.intercept = spacing * (l.index - jref - j0);
    l.slope = fb[0] + (perspective && fb.size() > 1 ? fb[1] * l.intercept : 0.0);
    out.push_back(l);
  }
  return out;
}

// Ideal lines re-estimated from the corrected points of a family (relative to the centre).
std::vector<IdealLine> refined_ideal_lines(const Family& f, const VoRadialModel& model,
                                           bool perspective) {
  struct LineSums {
    double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  };
  std::vector<LineSums> sums;
  std::vector<int> index;
  for (const auto& line : *f.lines) {
    LineSums s;
    for (const auto& q : line.points) {
      cv::Point2d u;
      if (!undistort_point(model, q, &u)) continue;
      const cv::Point2d v = u - model.center;
      const double t = line_run(v, f.horizontal), a = line_across(v, f.horizontal);
      s.n += 1;
      s.st += t;
      s.sv += a;
      s.stt += t * t;
      s.stv += t * a;
    }
    if (s.n < 2) continue;
    sums.push_back(s);
    index.push_back(line.index);
  }
  if (sums.size() < 3) {
    throw Error(std::string("radial fit: fewer than 3 ") + family_name(f.horizontal) +
                    " lines can be corrected by the model",
                Error::kModel);
  }
  const std::size_t n = sums.size();
  std::vector<double> slope(n), icpt(n), weight(n), jj(n);
  double jmid = 0;
  for (std::size_t i = 0; i < n; ++i) jmid += index[i];
  jmid /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) jj[i] = index[i] - jmid;
  if (!perspective) {
    // One slope for the family (pooled within-line regression), then equally spaced intercepts.
    double sxy = 0, sxx = 0;
    for (const auto& s : sums) {
      sxy += s.stv - s.st * s.sv / s.n;
      sxx += s.stt - s.st * s.st / s.n;
    }
    const double m = sxx > 0 ? sxy / sxx : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      slope[i] = m;
      icpt[i] = (sums[i].sv - m * sums[i].st) / sums[i].n;
      weight[i] = sums[i].n;
    }
    const std::vector<double> lin = polyfit(jj, icpt, weight, 1);
    for (std::size_t i = 0; i < n; ++i) icpt[i] = polyval(lin, jj[i]);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const auto& s = sums[i];
      const double dxx = s.stt - s.st * s.st / s.n;
      slope[i] = dxx > 0 ? (s.stv - s.st * s.sv / s.n) / dxx : 0.0;
      icpt[i] = (s.sv - slope[i] * s.st) / s.n;
      weight[i] = s.n;
    }
    // Projective spacing c = (alpha + beta j) / (1 + gamma j), linearized: c = alpha + beta j -
    // gamma j c.
    Eigen::MatrixXd a(static_cast<Eigen::Index>(n), 3);
    Eigen::VectorXd b(static_cast<Eigen::Index>(n));
    double jscale = 1;
    for (double v : jj) jscale = std::max(jscale, std::abs(v));
    double cscale = 1;
    for (double v : icpt) cscale = std::max(cscale, std::abs(v));
    for (std::size_t i = 0; i < n; ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      const double sw = std::sqrt(weight[i]);
      a(r, 0) = sw;
      a(r, 1) = sw * jj[i] / jscale;
      a(r, 2) = -sw * (jj[i] / jscale) * (icpt[i] / cscale);
      b(r) = sw * icpt[i] / cscale;
    }
    const Eigen::VectorXd p = a.colPivHouseholderQr().solve(b);
    for (std::size_t i = 0; i < n; ++i) {
      const double u = jj[i] / jscale;
      icpt[i] = cscale * (p(0) + p(1) * u) / (1.0 + p(2) * u);
    }
    // A pencil of lines: the slope is linear in the intercept.
    const std::vector<double> lin = polyfit(icpt, slope, weight, 1);
    for (std::size_t i = 0; i < n; ++i) slope[i] = polyval(lin, icpt[i]);
  }
  std::vector<IdealLine> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {index[i], slope[i], icpt[i]};
  return out;
}

// Monomial coefficients (in r) of sum_k c_k T_k(u), u = 2 r / range - 1 (Chebyshev T_k).
std::vector<double> chebyshev_to_monomial(const Eigen::VectorXd& c, double range) {
  const auto n = static_cast<std::size_t>(c.size());
  // Coefficients of T_k in u, by T_{k+1} = 2 u T_k - T_{k-1}.
  std::vector<std::vector<double>> t(n, std::vector<double>(n, 0.0));
  t[0][0] = 1.0;
  if (n > 1) t[1][1] = 1.0;
  for (std::size_t k = 2; k < n; ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      t[k][j] = (j > 0 ? 2.0 * t[k - 1][j - 1] : 0.0) - t[k - 2][j];
    }
  }
  std::vector<double> pu(n, 0.0);  // in u
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < n; ++j) pu[j] += c(static_cast<Eigen::Index>(k)) * t[k][j];
  }
  // (a r + b)^j with a = 2 / range, b = -1, expanded binomially.
  const double a = 2.0 / range;
  std::vector<double> out(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    double binom = 1.0;  // C(j, i)
    for (std::size_t i = 0; i <= j; ++i) {
      out[i] += pu[j] * binom * std::pow(a, static_cast<double>(i)) * (((j - i) % 2) ? -1.0 : 1.0);
      binom = binom * static_cast<double>(j - i) / static_cast<double>(i + 1);
    }
  }
  return out;
}

// Linear least squares for the backward coefficients from the rays' intersections with the
// ideal lines (a Chebyshev basis in r_u keeps the normal equations well conditioned, so no
// row matrix is stored). Returns the number of rows used.
int solve_backward(const Family* fams, const std::vector<IdealLine>* ideal,
                   const cv::Point2d& center, int num_coef, std::vector<double>* backward) {
  // Calls fn(r_u, weight, rhs) for every usable dot: rhs = weight * F(r_u) is the row.
  auto for_each_row = [&](auto&& fn) {
    for (int fi = 0; fi < 2; ++fi) {
      const Family& f = fams[fi];
      for (const auto& line : *f.lines) {
        const IdealLine* match = nullptr;
        for (const auto& il : ideal[fi]) {
          if (il.index == line.index) match = &il;
        }
        if (!match || std::abs(match->intercept) < 1e-9) continue;
        const double norm = std::hypot(1.0, match->slope);
        for (const auto& q : line.points) {
          const cv::Point2d v = q - center;
          const double den =
              line_across(v, f.horizontal) - match->slope * line_run(v, f.horizontal);
          if (den == 0) continue;
          const double t = match->intercept / den;
          if (!(t > 0.5 && t < 2.0)) continue;
          fn(t * std::hypot(v.x, v.y), match->intercept / norm, den / norm);
        }
      }
    }
  };
  int rows = 0;
  double rmax = 0;
  for_each_row([&](double r_u, double, double) {
    ++rows;
    rmax = std::max(rmax, r_u);
  });
  if (rows < 2 * num_coef || !(rmax > 0)) {
    std::ostringstream s;
    s << "radial fit: only " << rows << " usable dots for " << num_coef << " coefficients";
    throw Error(s.str(), Error::kModel);
  }
  const Eigen::Index k = num_coef;
  Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(k, k);
  Eigen::VectorXd atb = Eigen::VectorXd::Zero(k);
  Eigen::VectorXd basis(k);
  for_each_row([&](double r_u, double w, double rhs) {
    const double u = 2.0 * r_u / rmax - 1.0;
    basis(0) = w;
    if (k > 1) basis(1) = w * u;
    for (Eigen::Index i = 2; i < k; ++i) basis(i) = 2.0 * u * basis(i - 1) - basis(i - 2);
    ata.selfadjointView<Eigen::Lower>().rankUpdate(basis);
    atb += rhs * basis;
  });
  const Eigen::VectorXd c = ata.selfadjointView<Eigen::Lower>().ldlt().solve(atb);
  *backward = chebyshev_to_monomial(c, rmax);
  // Scale gauge: k0 = 1 (r_u -> k0 r_u rescales k_i by k0^-(i+1)).
  const double k0 = (*backward)[0];
  if (!(k0 > 0) || !std::isfinite(k0)) {
    throw Error("radial fit: the least-squares solution has a non-positive scale (k0)",
                Error::kModel);
  }
  double f = k0;
  for (auto& kk : *backward) {
    kk /= f;
    f *= k0;
  }
  return rows;
}

}  // namespace

VoRadialFit fit_radial(const GroupedLines& lines, const cv::Point2d& center, double max_radius,
                       const VoFitOptions& options) {
  if (options.num_coef < 1 || options.num_coef > 12) {
    throw Error("radial fit: num_coef must be 1..12, got " + std::to_string(options.num_coef),
                Error::kUsage);
  }
  for (bool h : {true, false}) {
    const auto& f = h ? lines.horizontal : lines.vertical;
    if (f.size() < 3) {
      std::ostringstream s;
      s << "radial fit: need at least 3 " << family_name(h) << " lines, found " << f.size();
      throw Error(s.str(), Error::kModel);
    }
  }
  const Family fams[2] = {{true, &lines.horizontal}, {false, &lines.vertical}};
  VoRadialFit fit;
  fit.model.center = center;
  std::vector<IdealLine> ideal[2] = {initial_ideal_lines(fams[0], center, options.perspective),
                                     initial_ideal_lines(fams[1], center, options.perspective)};
  fit.equations = solve_backward(fams, ideal, center, options.num_coef, &fit.model.backward);
  for (int it = 0; it < options.refine_iterations; ++it) {
    ideal[0] = refined_ideal_lines(fams[0], fit.model, options.perspective);
    ideal[1] = refined_ideal_lines(fams[1], fit.model, options.perspective);
    fit.equations = solve_backward(fams, ideal, center, options.num_coef, &fit.model.backward);
  }
  fit.horizontal = ideal[0];
  fit.vertical = ideal[1];

  // Forward polynomial r_u / r_d = sum f_i r_d^i fitted to the exact inverse of the backward one.
  const int nf = options.num_forward_coef > 0 ? options.num_forward_coef : options.num_coef;
  std::vector<double> rd, ratio, ru;
  constexpr int kSamples = 400;
  for (int i = 0; i <= kSamples; ++i) {
    const double r = max_radius * i / kSamples;
    double u = 0;
    if (r > 0 && !undistort_radius(fit.model.backward, r, &u)) break;
    rd.push_back(r);
    ru.push_back(u);
    ratio.push_back(r > 0 ? u / r : 1.0 / fit.model.backward[0]);
  }
  if (static_cast<int>(rd.size()) > nf) {
    fit.model.forward = polyfit(rd, ratio, {}, nf - 1);
    for (std::size_t i = 0; i < rd.size(); ++i) {
      fit.forward_max_error = std::max(fit.forward_max_error,
                                       std::abs(rd[i] * polyval(fit.model.forward, rd[i]) - ru[i]));
    }
  }
  return fit;
}

std::vector<std::vector<double>> corrected_line_residuals(const std::vector<GridLine>& lines,
                                                          bool horizontal,
                                                          const VoRadialModel& model) {
  std::vector<std::vector<double>> out;
  out.reserve(lines.size());
  for (const auto& line : lines) {
    std::vector<double> r(line.points.size(), std::numeric_limits<double>::quiet_NaN());
    std::vector<cv::Point2d> u(line.points.size());
    std::vector<char> ok(line.points.size(), 0);
    double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      if (!undistort_point(model, line.points[i], &u[i])) continue;
      ok[i] = 1;
      const cv::Point2d v = u[i] - model.center;
      const double t = line_run(v, horizontal), a = line_across(v, horizontal);
      n += 1;
      st += t;
      sv += a;
      stt += t * t;
      stv += t * a;
    }
    if (n >= 2) {
      const double dxx = stt - st * st / n;
      const double m = dxx > 0 ? (stv - st * sv / n) / dxx : 0.0;
      const double c = (sv - m * st) / n;
      const double norm = std::hypot(1.0, m);
      for (std::size_t i = 0; i < line.points.size(); ++i) {
        if (!ok[i]) continue;
        const cv::Point2d v = u[i] - model.center;
        r[i] = std::abs(line_across(v, horizontal) - m * line_run(v, horizontal) - c) / norm;
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

GroupedLines undistort_lines(const GroupedLines& lines, const VoRadialModel& model) {
  GroupedLines out = lines;
  for (auto* fam : {&out.horizontal, &out.vertical}) {
    for (auto& line : *fam) {
      std::vector<cv::Point2d> pts;
      pts.reserve(line.points.size());
      for (const auto& q : line.points) {
        cv::Point2d u;
        if (undistort_point(model, q, &u)) pts.push_back(u);
      }
      line.points.swap(pts);
    }
  }
  return out;
}

RadialMonotonic check_radial_monotonic(const std::vector<double>& backward, double max_radius) {
  RadialMonotonic out;
  out.max_radius = max_radius;
  out.largest_valid_radius = max_radius;
  const double h = std::max(max_radius, 1.0) / 2000.0;
  double r = 0;
  while (distort_radius(backward, r) < max_radius) {
    const double next = r + h;
    if (!(distort_radius_slope(backward, next) > 0)) {
      // Bisect the first non-positive slope in (r, next].
      double lo = r, hi = next;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (distort_radius_slope(backward, mid) > 0 ? lo : hi) = mid;
      }
      out.ok = false;
      out.largest_valid_radius = distort_radius(backward, lo);
      return out;
    }
    r = next;
    if (r > 20.0 * std::max(max_radius, 1.0)) {
      out.ok = false;
      out.largest_valid_radius = distort_radius(backward, r);
      return out;
    }
  }
  return out;
}

double max_corner_radius(const cv::Point2d& center, int width, int height) {
  double r = 0;
  for (double x : {0.0, width - 1.0}) {
    for (double y : {0.0, height - 1.0}) r = std::max(r, std::hypot(x - center.x, y - center.y));
  }
  return r;
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Lens model point maps (OpenCV's and discorpy's formulas), their Newton inverses, the fold check.
#include "host/lens/lens_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "host/util/error.h"

namespace ldc {
namespace {

constexpr int kNewtonIterations = 100;
constexpr int kDampingSteps = 40;
constexpr int kScanSamples = 8192;      // samples of the radial function in check_monotonic
constexpr int kBisectionSteps = 200;    // refinement of the first invalid radius (to the last ulp)
constexpr int kForwardScanFactor = 64;  // forward radial: r_d scanned up to this many sample spans
constexpr double kHalfPi = 1.57079632679489661923;

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

// ---- Brown-Conrady + rational
// --------------------------------------------------------------------

// kr(s) = (1 + k1 s + k2 s^2 + k3 s^3) / (1 + k4 s + k5 s^2 + k6 s^3), s = r^2, and d kr / d s.
struct BrownRadial {
  double kr = 1;
  double dkr_ds = 0;
  double den = 1;
};

BrownRadial brown_radial(const std::array<double, 8>& k, double s) {
  BrownRadial b;
  const double num = 1 + s * (k[0] + s * (k[1] + s * k[4]));
  b.den = 1 + s * (k[5] + s * (k[6] + s * k[7]));
  const double dnum = k[0] + s * (2 * k[1] + 3 * s * k[4]);
  const double dden = k[5] + s * (2 * k[6] + 3 * s * k[7]);
  b.kr = num / b.den;
  b.dkr_ds = (dnum * b.den - num * dden) / (b.den * b.den);
  return b;
}

// Normalized undistorted (x, y) -> normalized distorted (xd, yd) and, optionally, the Jacobian.
bool brown_distort(const std::array<double, 8>& k, double x, double y, double* xd, double* yd,
                   double jac[4]) {
  const double s = x * x + y * y;
  const BrownRadial b = brown_radial(k, s);
  if (!(b.den > 0)) return false;
  const double p1 = k[2], p2 = k[3];
  *xd = x * b.kr + 2 * p1 * x * y + p2 * (s + 2 * x * x);
  *yd = y * b.kr + p1 * (s + 2 * y * y) + 2 * p2 * x * y;
  if (jac != nullptr) {
    const double dkr_dx = b.dkr_ds * 2 * x, dkr_dy = b.dkr_ds * 2 * y;
    jac[0] = b.kr + x * dkr_dx + 2 * p1 * y + 6 * p2 * x;  // d xd / d x
    jac[1] = x * dkr_dy + 2 * p1 * x + 2 * p2 * y;         // d xd / d y
    jac[2] = y * dkr_dx + 2 * p1 * x + 2 * p2 * y;         // d yd / d x
    jac[3] = b.kr + y * dkr_dy + 6 * p1 * y + 2 * p2 * x;  // d yd / d y
  }
  return std::isfinite(*xd) && std::isfinite(*yd);
}

// Inverse of brown_distort by damped Newton, started at the distorted point.
bool brown_undistort(const std::array<double, 8>& k, double xd, double yd, double* x, double* y) {
  double cx = xd, cy = yd;
  double fx = 0, fy = 0, jac[4];
  if (!brown_distort(k, cx, cy, &fx, &fy, jac)) return false;
  double ex = fx - xd, ey = fy - yd;
  double err = std::hypot(ex, ey);
  const double tol = 1e-15 * std::max(1.0, std::hypot(xd, yd));
  for (int it = 0; it < kNewtonIterations && err > tol; ++it) {
    const double det = jac[0] * jac[3] - jac[1] * jac[2];
    if (!(std::fabs(det) > 0) || !std::isfinite(det)) return false;
    const double dx = (jac[3] * ex - jac[1] * ey) / det;
    const double dy = (jac[0] * ey - jac[2] * ex) / det;
    double step = 1;
    bool improved = false;
    for (int d = 0; d < kDampingSteps; ++d, step *= 0.5) {
      const double nx = cx - step * dx, ny = cy - step * dy;
      double gx = 0, gy = 0, njac[4];
      if (!brown_distort(k, nx, ny, &gx, &gy, njac)) continue;
      const double nerr = std::hypot(gx - xd, gy - yd);
      if (nerr < err) {
        cx = nx;
        cy = ny;
        ex = gx - xd;
        ey = gy - yd;
        err = nerr;
        std::copy(njac, njac + 4, jac);
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  if (!(err <= 1e-12 * std::max(1.0, std::hypot(xd, yd)))) return false;
  // The root must lie on the unfolded branch: the Jacobian keeps its orientation there.
  if (!(jac[0] * jac[3] - jac[1] * jac[2] > 0)) return false;
  *x = cx;
  *y = cy;
  return true;
}

// ---- Fisheye (Kannala-Brandt as cv::fisheye)
// ------------------------------------------------------

double fisheye_theta_d(const std::array<double, 4>& k, double t) {
  const double t2 = t * t;
  return t * (1 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
}

double fisheye_dtheta_d(const std::array<double, 4>& k, double t) {
  const double t2 = t * t;
  return 1 + t2 * (3 * k[0] + t2 * (5 * k[1] + t2 * (7 * k[2] + t2 * 9 * k[3])));
}

// ---- discorpy radial polynomial
// ---------------------------------------------------------------------

// F(r) = sum k_i r^i.
double poly(const std::vector<double>& k, double r) {
  double v = 0;
  for (std::size_t i = k.size(); i-- > 0;) v = v * r + k[i];
  return v;
}

// d (r F(r)) / d r = sum (i+1) k_i r^i.
double poly_rf_derivative(const std::vector<double>& k, double r) {
  double v = 0;
  for (std::size_t i = k.size(); i-- > 0;) v = v * r + static_cast<double>(i + 1) * k[i];
  return v;
}

// Solves g(x) = target for x in [0, x_max) where g is increasing from g(0) = 0, by Newton with
// bisection safeguards. value_and_slope(x, &g, &dg) returns false where g is undefined.
template <class Fn>
bool solve_increasing(const Fn& value_and_slope, double target, double x0, double x_max,
                      double* x_out) {
  if (target == 0) {
    *x_out = 0;
    return true;
  }
  double lo = 0, hi = x_max;  // g(lo) < target; g(hi) > target once known
  double x = std::max(x0, 0.0);
  if (!(x < x_max)) x = 0.5 * x_max;
  const double tol = 1e-14 * std::max(1.0, std::fabs(target));
  for (int it = 0; it < kNewtonIterations; ++it) {
    double g = 0, dg = 0;
    if (!value_and_slope(x, &g, &dg) || !(dg > 0)) return false;
    const double f = g - target;
    if (std::fabs(f) <= tol) {
      *x_out = x;
      return true;
    }
    if (f < 0) {
      lo = x;
    } else {
      hi = x;
    }
    double nx = x - f / dg;
    if (!(nx > lo && nx < hi)) nx = std::isfinite(hi) ? 0.5 * (lo + hi) : 2 * x + 1;
    if (nx == x) {
      *x_out = x;
      return std::fabs(f) <= 1e3 * tol;
    }
    x = nx;
  }
  return false;
}

// Solves r F(r) = target for r >= 0 (F(r) = sum k_i r^i): the distorted radius of a forward model,
// or the undistorted radius of a backward one.
bool solve_r_times_poly(const std::vector<double>& k, double target, double* r_out) {
  const double k0 = k.empty() ? 0 : k[0];
  const double guess = k0 > 0 ? target / k0 : target;
  return solve_increasing(
      [&k](double r, double* g, double* dg) {
        *g = r * poly(k, r);
        *dg = poly_rf_derivative(k, r);
        return std::isfinite(*g) && std::isfinite(*dg);
      },
      target, guess, std::numeric_limits<double>::infinity(), r_out);
}

// First point of [a, b] where valid() turns false (b if it never does), refined by bisection.
template <class Pred>
double first_invalid(const Pred& valid, double a, double b, bool* found) {
  *found = false;
  if (!valid(a)) {
    *found = true;
    return a;
  }
  double prev = a;
  for (int i = 1; i <= kScanSamples; ++i) {
    const double t = i == kScanSamples ? b : a + (b - a) * i / kScanSamples;
    if (!valid(t)) {
      double lo = prev, hi = t;
      for (int j = 0; j < kBisectionSteps && hi - lo > 0; ++j) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (valid(mid) ? lo : hi) = mid;
      }
      *found = true;
      return lo;
    }
    prev = t;
  }
  return b;
}

bool model_is_finite(const LensModel& lens) {
  auto finite = [](double v) { return std::isfinite(v); };
  switch (lens.kind) {
    case LensKind::kBrown:
      return std::all_of(lens.brown.begin(), lens.brown.end(), finite);
    case LensKind::kFisheye:
      return std::all_of(lens.fisheye.begin(), lens.fisheye.end(), finite);
    case LensKind::kRadial:
      return std::all_of(lens.radial.begin(), lens.radial.end(), finite);
  }
  return false;
}

}  // namespace

std::string lens_kind_name(LensKind kind) {
  return enum_name(kLensKindNames, kind);
}

std::string map_direction_name(MapDirection direction) {
  return direction == MapDirection::kUndistortedToDistorted ? "undistorted_to_distorted"
                                                            : "distorted_to_undistorted";
}

std::string describe_lens(const LensModel& lens) {
  std::string s = lens_kind_name(lens.kind);
  if (lens.kind == LensKind::kRadial) {
    s += lens.direction == MapDirection::kUndistortedToDistorted ? " (backward)" : " (forward)";
    s += " center=(" + fmt(lens.xcenter) + ", " + fmt(lens.ycenter) + ") coefficients=[";
    for (std::size_t i = 0; i < lens.radial.size(); ++i) s += (i ? ", " : "") + fmt(lens.radial[i]);
    return s + "]";
  }
  if (lens.kind == LensKind::kBrown && lens.rational) s += " (rational)";
  s += " fx=" + fmt(lens.camera.fx) + " fy=" + fmt(lens.camera.fy) + " cx=" + fmt(lens.camera.cx) +
       " cy=" + fmt(lens.camera.cy);
  if (lens.kind == LensKind::kBrown) {
    static const char* const kNames[8] = {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};
    const std::size_t n =
        lens.rational || lens.brown[5] != 0 || lens.brown[6] != 0 || lens.brown[7] != 0 ? 8 : 5;
    for (std::size_t i = 0; i < n; ++i)
      s += std::string(" ") + kNames[i] + "=" + fmt(lens.brown[i]);
  } else {
    for (std::size_t i = 0; i < 4; ++i)
      s += " k" + std::to_string(i + 1) + "=" + fmt(lens.fisheye[i]);
  }
  return s;
}

bool distort_point(const LensModel& lens, double xn, double yn, double* src_x, double* src_y) {
  switch (lens.kind) {
    case LensKind::kBrown: {
      double xd = 0, yd = 0;
      if (!brown_distort(lens.brown, xn, yn, &xd, &yd, nullptr)) return false;
      *src_x = lens.camera.fx * xd + lens.camera.cx;
      *src_y = lens.camera.fy * yd + lens.camera.cy;
      return true;
    }
    case LensKind::kFisheye: {
      const double r = std::sqrt(xn * xn + yn * yn);
      const double theta = std::atan(r);
      const double scale = r == 0 ? 1.0 : fisheye_theta_d(lens.fisheye, theta) / r;
      *src_x = lens.camera.fx * xn * scale + lens.camera.cx;
      *src_y = lens.camera.fy * yn * scale + lens.camera.cy;
      return std::isfinite(*src_x) && std::isfinite(*src_y);
    }
    case LensKind::kRadial: {
      double factor = 1;
      if (lens.direction == MapDirection::kUndistortedToDistorted) {
        factor = poly(lens.radial, std::hypot(xn, yn));
      } else {
        const double r_u = std::hypot(xn, yn);
        double r_d = 0;
        if (r_u > 0) {
          if (!solve_r_times_poly(lens.radial, r_u, &r_d)) return false;
          factor = r_d / r_u;
        } else {
          const double k0 = lens.radial.empty() ? 0 : lens.radial[0];
          if (!(k0 > 0)) return false;
          factor = 1 / k0;
        }
      }
      *src_x = lens.xcenter + factor * xn;
      *src_y = lens.ycenter + factor * yn;
      return std::isfinite(*src_x) && std::isfinite(*src_y);
    }
  }
  return false;
}

bool undistort_point(const LensModel& lens, double src_x, double src_y, double* xn, double* yn) {
  switch (lens.kind) {
    case LensKind::kBrown: {
      if (lens.camera.fx == 0 || lens.camera.fy == 0) return false;
      const double xd = (src_x - lens.camera.cx) / lens.camera.fx;
      const double yd = (src_y - lens.camera.cy) / lens.camera.fy;
      return brown_undistort(lens.brown, xd, yd, xn, yn);
    }
    case LensKind::kFisheye: {
      if (lens.camera.fx == 0 || lens.camera.fy == 0) return false;
      const double xd = (src_x - lens.camera.cx) / lens.camera.fx;
      const double yd = (src_y - lens.camera.cy) / lens.camera.fy;
      const double theta_d = std::hypot(xd, yd);
      if (theta_d == 0) {
        *xn = 0;
        *yn = 0;
        return true;
      }
      const std::array<double, 4>& k = lens.fisheye;
      double theta = 0;
      if (!solve_increasing(
              [&k](double t, double* g, double* dg) {
                *g = fisheye_theta_d(k, t);
                *dg = fisheye_dtheta_d(k, t);
                return std::isfinite(*g) && std::isfinite(*dg);
              },
              theta_d, theta_d, kHalfPi, &theta))
        return false;
      if (!(theta < kHalfPi)) return false;
      const double scale = std::tan(theta) / theta_d;
      *xn = xd * scale;
      *yn = yd * scale;
      return std::isfinite(*xn) && std::isfinite(*yn);
    }
    case LensKind::kRadial: {
      const double xd = src_x - lens.xcenter, yd = src_y - lens.ycenter;
      double factor = 1;
      if (lens.direction == MapDirection::kDistortedToUndistorted) {
        factor = poly(lens.radial, std::hypot(xd, yd));
      } else {
        const double r_d = std::hypot(xd, yd);
        double r_u = 0;
        if (r_d > 0) {
          if (!solve_r_times_poly(lens.radial, r_d, &r_u)) return false;
          factor = r_u / r_d;
        } else {
          const double k0 = lens.radial.empty() ? 0 : lens.radial[0];
          if (!(k0 > 0)) return false;
          factor = 1 / k0;
        }
      }
      *xn = factor * xd;
      *yn = factor * yd;
      return std::isfinite(*xn) && std::isfinite(*yn);
    }
  }
  return false;
}

bool radial_profile(const LensModel& lens, double r_undistorted, double* r_distorted) {
  const double r = r_undistorted;
  switch (lens.kind) {
    case LensKind::kBrown: {
      const BrownRadial b = brown_radial(lens.brown, r * r);
      if (!(b.den > 0)) return false;
      *r_distorted = r * b.kr;
      return std::isfinite(*r_distorted);
    }
    case LensKind::kFisheye:
      *r_distorted = fisheye_theta_d(lens.fisheye, std::atan(r));
      return std::isfinite(*r_distorted);
    case LensKind::kRadial:
      if (lens.direction == MapDirection::kUndistortedToDistorted) {
        *r_distorted = r * poly(lens.radial, r);
        return std::isfinite(*r_distorted);
      }
      return solve_r_times_poly(lens.radial, r, r_distorted);
  }
  return false;
}

MonotonicCheck check_monotonic(const LensModel& lens, double max_radius) {
  if (!(max_radius >= 0) || !std::isfinite(max_radius))
    throw Error("check_monotonic: radius " + fmt(max_radius) + " is not a finite value >= 0",
                Error::kModel);
  MonotonicCheck c{true, max_radius, max_radius, ""};
  if (!model_is_finite(lens)) {
    c.ok = false;
    c.largest_valid_radius = 0;
    c.detail = "the coefficients are not all finite";
    return c;
  }
  bool found = false;
  switch (lens.kind) {
    case LensKind::kBrown: {
      const std::array<double, 8>& k = lens.brown;
      auto valid = [&k](double r) {
        const double s = r * r;
        const BrownRadial b = brown_radial(k, s);
        return b.den > 0 && b.kr + 2 * s * b.dkr_ds > 0;
      };
      const double edge = first_invalid(valid, 0, max_radius, &found);
      if (found) {
        const double past = std::nextafter(edge, std::numeric_limits<double>::infinity());
        const bool den_root = !(brown_radial(k, past * past).den > 0);
        c.detail = den_root ? "the rational denominator 1 + k4 r^2 + k5 r^4 + k6 r^6 reaches 0 at "
                              "normalized undistorted radius " +
                                  fmt(edge)
                            : "r_d(r_u) = r_u kr(r_u) stops increasing at normalized undistorted "
                              "radius " +
                                  fmt(edge);
        c.largest_valid_radius = edge;
      }
      break;
    }
    case LensKind::kFisheye: {
      const std::array<double, 4>& k = lens.fisheye;
      auto valid = [&k](double t) { return fisheye_dtheta_d(k, t) > 0; };
      const double edge = first_invalid(valid, 0, std::atan(max_radius), &found);
      if (found) {
        c.largest_valid_radius = std::tan(edge);
        c.detail = "theta_d(theta) stops increasing at theta = " + fmt(edge) +
                   " rad (normalized undistorted radius " + fmt(c.largest_valid_radius) + ")";
      }
      break;
    }
    case LensKind::kRadial: {
      const std::vector<double>& k = lens.radial;
      auto valid = [&k](double r) { return poly_rf_derivative(k, r) > 0; };
      if (lens.direction == MapDirection::kUndistortedToDistorted) {
        const double edge = first_invalid(valid, 0, max_radius, &found);
        if (found) {
          c.largest_valid_radius = edge;
          c.detail = "r_d(r_u) = r_u * sum k_i r_u^i stops increasing at undistorted radius " +
                     fmt(edge) + " px";
        }
        break;
      }
      // Forward model r_u = r_d F(r_d): scan r_d until r_u reaches max_radius or the model folds.
      if (max_radius == 0) break;
      const double k0 = k.empty() ? 0 : k[0];
      if (!(k0 > 0)) {
        c.ok = false;
        c.largest_valid_radius = 0;
        c.detail = "k0 = " + fmt(k0) + " <= 0: r_u(r_d) does not increase from the centre";
        return c;
      }
      const double span = max_radius / k0;
      for (int block = 0; block < kForwardScanFactor; ++block) {
        const double a = span * block, b = span * (block + 1);
        const double edge = first_invalid(valid, a, b, &found);
        const double r_u_edge = edge * poly(k, edge);
        if (found || r_u_edge >= max_radius) {
          if (r_u_edge < max_radius) {
            c.largest_valid_radius = r_u_edge;
            c.detail = "r_u(r_d) = r_d * sum k_i r_d^i stops increasing at distorted radius " +
                       fmt(edge) + " px (undistorted radius " + fmt(r_u_edge) + " px)";
          } else {
            found = false;
          }
          break;
        }
        if (block == kForwardScanFactor - 1) {
          found = true;
          c.largest_valid_radius = r_u_edge;
          c.detail = "r_u(r_d) reaches only " + fmt(r_u_edge) + " px at distorted radius " +
                     fmt(b) + " px";
        }
      }
      break;
    }
  }
  c.ok = !found;
  if (c.ok) c.largest_valid_radius = max_radius;
  return c;
}

}  // namespace ldc

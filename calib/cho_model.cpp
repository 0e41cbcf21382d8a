// SPDX-License-Identifier: Apache-2.0
// S.-B. Cho's radial model r_d = r_u (1 + k1 r_u^2 + k2 r_u^4): evaluation, inversion, conversion
// to an ldc lens and the check that it describes a whole image.
#include "calib/cho_model.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "calib/radial_fit.h"
#include "host/util/error.h"

namespace ldc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double cho_fold_radius(double k1, double k2) {
  // 5 k2 t^2 + 3 k1 t + 1 = 0, t = r^2 > 0.
  double t = kInf;
  if (k2 == 0) {
    if (k1 < 0) t = -1.0 / (3.0 * k1);
  } else {
    const double disc = 9.0 * k1 * k1 - 20.0 * k2;
    if (disc >= 0) {
      // Stable roots: q = -(3 k1 + sign(k1) sqrt(disc)) / 2; t1 = q / (5 k2), t2 = 1 / q.
      const double sq = std::sqrt(disc);
      const double q = -0.5 * (3.0 * k1 + (k1 >= 0 ? sq : -sq));
      for (double r : {q / (5.0 * k2), q != 0 ? 1.0 / q : kInf}) {
        if (r > 0 && r < t) t = r;
      }
    }
  }
  return std::isfinite(t) ? std::sqrt(t) : kInf;
}

double cho_distort_radius(const ChoModel& m, double r_u) {
  const double r2 = r_u * r_u;
  return r_u * (1.0 + r2 * (m.k1 + m.k2 * r2));
}

bool cho_undistort_radius(const ChoModel& m, double r_d, double* r_u) {
  return ChoInverse(m).radius(r_d, r_u);
}

cv::Point2d cho_distort(const ChoModel& m, const cv::Point2d& p) {
  const cv::Point2d v = p - m.center;
  const double r2 = v.dot(v);
  return m.center + v * (1.0 + r2 * (m.k1 + m.k2 * r2));
}

bool cho_undistort(const ChoModel& m, const cv::Point2d& p, cv::Point2d* u) {
  return ChoInverse(m).point(p, u);
}

LensModel cho_to_lens(const ChoModel& m, int image_width, int image_height) {
  LensModel lens;
  lens.kind = LensKind::kRadial;
  lens.direction = MapDirection::kUndistortedToDistorted;
  lens.image_width = image_width;
  lens.image_height = image_height;
  lens.xcenter = m.center.x;
  lens.ycenter = m.center.y;
  lens.radial = {1.0, 0.0, m.k1, 0.0, m.k2};
  return lens;
}

ChoInverse::ChoInverse(const ChoModel& m)
    : m_(m),
      fold_(cho_fold_radius(m.k1, m.k2)),
      rd_fold_(std::isfinite(fold_) ? cho_distort_radius(m, fold_) : kInf) {}

bool ChoInverse::radius(double r_d, double* r_u) const {
  if (!(r_d >= 0) || !std::isfinite(r_d)) return false;
  if (r_d == 0) {
    *r_u = 0;
    return true;
  }
  if (r_d > rd_fold_) return false;
  double lo = 0, hi = fold_;
  if (!std::isfinite(hi)) {
    hi = r_d;
    for (int grow = 0; cho_distort_radius(m_, hi) < r_d; ++grow) {
      if (grow > 60) return false;
      hi *= 2;
    }
  }
  // Series inverse of r_d = r_u (1 + k1 r_u^2 + k2 r_u^4) to fourth order as the start.
  const double q = r_d * r_d;
  double u = r_d * (1.0 - m_.k1 * q + (3.0 * m_.k1 * m_.k1 - m_.k2) * q * q);
  if (!(u > lo && u < hi)) u = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double u2 = u * u;
    const double f = u * (1.0 + u2 * (m_.k1 + m_.k2 * u2)) - r_d;
    if (f > 0) {
      hi = u;
    } else {
      lo = u;
    }
    const double fp = 1.0 + u2 * (3.0 * m_.k1 + 5.0 * m_.k2 * u2);
    double next = fp > 0 ? u - f / fp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - u) <= 1e-12 * (1.0 + r_d)) {
      *r_u = next;
      return true;
    }
    u = next;
  }
  *r_u = u;
  return std::abs(cho_distort_radius(m_, u) - r_d) <= 1e-9 * (1.0 + r_d);
}

bool ChoInverse::point(const cv::Point2d& p, cv::Point2d* u) const {
  const cv::Point2d v = p - m_.center;
  const double rd = std::hypot(v.x, v.y);
  if (rd == 0) {
    *u = p;
    return true;
  }
  double ru = 0;
  if (!radius(rd, &ru)) return false;
  *u = m_.center + v * (ru / rd);
  return true;
}

std::string describe_cho(const ChoModel& m) {
  std::ostringstream s;
  s << "centre (" << m.center.x << ", " << m.center.y << "), k1 = " << m.k1 << ", k2 = " << m.k2;
  return s.str();
}

MonotonicCheck check_cho_model(const ChoModel& m, int width, int height, const std::string& what) {
  const cv::Point2d c = m.center;
  if (!(c.x >= 0 && c.x <= width - 1 && c.y >= 0 && c.y <= height - 1)) {
    std::ostringstream s;
    s << what << ": the centre of distortion (" << c.x << ", " << c.y << ") is outside the "
      << width << "x" << height << " image: the lines show no consistent radial distortion ("
      << describe_cho(m) << ")";
    throw Error(s.str(), Error::kModel);
  }
  const LensModel lens = cho_to_lens(m, width, height);
  const double corner = max_corner_radius(c, width, height);
  double ru = 0;
  if (cho_undistort_radius(m, corner, &ru)) {
    const MonotonicCheck mc = check_monotonic(lens, ru);
    if (mc.ok) return mc;
  }
  const double fold = cho_fold_radius(m.k1, m.k2);
  const MonotonicCheck mc = check_monotonic(lens, std::isfinite(fold) ? 1.5 * fold : 4.0 * corner);
  std::ostringstream s;
  s << what << ": the fitted model (" << describe_cho(m)
    << ") is not monotonic over the image: it folds at "
    << "undistorted radius " << mc.largest_valid_radius << " px (distorted radius "
    << cho_distort_radius(m, mc.largest_valid_radius) << " px), but the farthest image corner is "
    << corner << " px from the centre" << (mc.detail.empty() ? "" : " (" + mc.detail + ")")
    << "; use a target that covers the corners or fix the centre";
  throw Error(s.str(), Error::kModel);
}

}  // namespace ldc

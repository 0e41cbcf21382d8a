// SPDX-License-Identifier: Apache-2.0
// Centre of distortion of grouped lines (Vo et al. 2015): coarse (zero-curvature lines) and fine
// (pattern search on the straightness of the corrected lines).
#include "calib/radial_center.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <vector>

#include "calib/line_residuals.h"
#include "calib/polyfit.h"
#include "host/util/error.h"

namespace ldc {
namespace {

// The zero-curvature line of a family: intercept c* and slope b* (relative to the parabolas'
// origin), from fits of a and b against c. `half_length` is each line's half extent along its
// running coordinate (the sagitta is a * half_length^2), `points` its number of points.
void zero_curvature_line(const std::vector<Parabola>& p, const std::vector<double>& half_length,
                         const std::vector<std::size_t>& points, bool horizontal, double* c_star,
                         double* b_star) {
  const std::size_t n = p.size();
  // The bow of the most curved line, px: below kMinSagitta the image shows no distortion to fit.
  constexpr double kMinSagitta = 0.1;
  double sagitta = 0;
  for (std::size_t i = 0; i < n; ++i)
    sagitta = std::max(sagitta, std::abs(p[i].a) * half_length[i] * half_length[i]);
  // a(c) and b(c) over all lines (a is odd-ish in the distance from the centre: a cubic; b
  // carries the perspective trend: a quadratic), weighted by the precision of a (points x
  // length^4). The root of a(c) is polished from the linear estimate.
  std::vector<double> c, a, b, w;
  for (std::size_t i = 0; i < n; ++i) {
    c.push_back(p[i].c);
    a.push_back(p[i].a);
    b.push_back(p[i].b);
    w.push_back(std::pow(half_length[i] / half_length[0], 4.0) * static_cast<double>(points[i]));
  }
  const std::vector<double> fa = polyfit(c, a, w, 1);
  if (!(sagitta >= kMinSagitta) || !(std::abs(fa[1]) > 0) || !std::isfinite(fa[0] / fa[1])) {
    std::ostringstream s;
    s << "centre of distortion: the " << family_name(horizontal) << " lines are straight to within "
      << sagitta
      << " px and their curvature shows no trend across the image (no measurable radial "
         "distortion)";
    throw Error(s.str(), Error::kModel);
  }
  double root = -fa[0] / fa[1];
  if (n >= 6) {
    const std::vector<double> fa3 = polyfit(c, a, w, 3);
    for (int it = 0; it < 30; ++it) {
      const double d = polyder(fa3, root);
      if (!(std::abs(d) > 0)) break;
      const double step = polyval(fa3, root) / d;
      root -= step;
      if (std::abs(step) < 1e-9) break;
    }
    if (!std::isfinite(root)) root = -fa[0] / fa[1];
  }
  *c_star = root;
  const std::vector<double> fb = polyfit(c, b, w, n >= 5 ? 2 : 0);
  *b_star = polyval(fb, *c_star);
}

std::vector<std::size_t> point_counts(const std::vector<GridLine>& lines) {
  std::vector<std::size_t> out;
  for (const auto& l : lines) out.push_back(l.points.size());
  return out;
}

std::vector<double> half_lengths(const std::vector<GridLine>& lines, bool horizontal) {
  std::vector<double> out;
  for (const auto& l : lines) {
    double lo = 1e300, hi = -1e300;
    for (const auto& q : l.points) {
      const double t = horizontal ? q.x : q.y;
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    out.push_back(l.points.empty() ? 0.0 : 0.5 * (hi - lo));
  }
  return out;
}

cv::Point2d mean_point(const GroupedLines& lines) {
  cv::Point2d s(0, 0);
  double n = 0;
  for (const auto* f : {&lines.horizontal, &lines.vertical}) {
    for (const auto& l : *f) {
      for (const auto& q : l.points) {
        s += q;
        n += 1;
      }
    }
  }
  return n > 0 ? s / n : s;
}

}  // namespace

cv::Point2d find_center_coarse(const GroupedLines& lines) {
  for (bool h : {true, false}) {
    const auto& f = h ? lines.horizontal : lines.vertical;
    if (f.size() < 3) {
      std::ostringstream s;
      s << "centre of distortion: need at least 3 " << family_name(h) << " lines, found "
        << f.size();
      throw Error(s.str(), Error::kModel);
    }
  }
  const cv::Point2d o = mean_point(lines);
  double ch = 0, bh = 0, cv_ = 0, bv = 0;
  zero_curvature_line(fit_parabolas(lines.horizontal, true, o),
                      half_lengths(lines.horizontal, true), point_counts(lines.horizontal), true,
                      &ch, &bh);
  zero_curvature_line(fit_parabolas(lines.vertical, false, o), half_lengths(lines.vertical, false),
                      point_counts(lines.vertical), false, &cv_, &bv);
  // y = bh x + ch and x = bv y + cv_ (relative to o).
  const double det = 1.0 - bh * bv;
  const double x = (bv * ch + cv_) / det;
  const double y = bh * x + ch;
  return o + cv::Point2d(x, y);
}

cv::Point2d find_center_coarse_midpoint(const GroupedLines& lines) {
  double c[2] = {0, 0}, b[2] = {0, 0};
  for (bool h : {true, false}) {
    const auto& f = h ? lines.horizontal : lines.vertical;
    if (f.size() < 3) {
      std::ostringstream s;
      s << "centre of distortion: need at least 3 " << family_name(h) << " lines, found "
        << f.size();
      throw Error(s.str(), Error::kModel);
    }
    const std::vector<Parabola> p = fit_parabolas(f, h, cv::Point2d(0, 0));
    std::size_t k = 1;
    while (k < p.size() && (p[k - 1].a > 0) == (p[k].a > 0)) ++k;
    if (k == p.size()) {
      std::ostringstream s;
      s << "centre of distortion: the curvature of the " << family_name(h)
        << " lines never changes sign (the centre is not inside the target)";
      throw Error(s.str(), Error::kModel);
    }
    c[h ? 0 : 1] = 0.5 * (p[k - 1].c + p[k].c);
    b[h ? 0 : 1] = 0.5 * (p[k - 1].b + p[k].b);
  }
  // y = b0 x + c0 (horizontal family) and x = b1 y + c1 (vertical family), image coordinates.
  const double det = 1.0 - b[0] * b[1];
  const double x = (b[1] * c[0] + c[1]) / det;
  return {x, b[0] * x + c[0]};
}

cv::Point2d find_center_fine(const GroupedLines& lines, const cv::Point2d& start, double max_radius,
                             const VoFitOptions& fit_options, const FineCenterOptions& options) {
  // One refinement is enough to rank candidates (the final fit uses fit_options as given).
  VoFitOptions quick = fit_options;
  quick.refine_iterations = std::min(quick.refine_iterations, 1);
  auto metric = [&](const cv::Point2d& c) {
    try {
      const VoRadialFit fit = fit_radial(lines, c, max_radius, quick);
      const Residuals r = straightness_residuals(undistort_lines(lines, fit.model), c);
      const double n = r.horizontal.all.count + r.vertical.all.count;
      if (n <= 0) return std::numeric_limits<double>::infinity();
      const double s2 = r.horizontal.all.rms * r.horizontal.all.rms * r.horizontal.all.count +
                        r.vertical.all.rms * r.vertical.all.rms * r.vertical.all.count;
      return std::sqrt(s2 / n);
    } catch (const Error&) {
      return std::numeric_limits<double>::infinity();
    }
  };
  cv::Point2d best = start;
  double f_best = metric(start);
  double step = options.step;
  while (step >= options.min_step) {
    cv::Point2d cand_best = best;
    double f_cand = f_best;
    // Compass search: the four axis neighbours at the current step.
    for (const cv::Point2d d :
         {cv::Point2d(1, 0), cv::Point2d(-1, 0), cv::Point2d(0, 1), cv::Point2d(0, -1)}) {
      const cv::Point2d c = best + d * step;
      if (std::abs(c.x - start.x) > options.radius || std::abs(c.y - start.y) > options.radius)
        continue;
      const double f = metric(c);
      if (f < f_cand) {
        f_cand = f;
        cand_best = c;
      }
    }
    if (f_cand < f_best) {
      best = cand_best;
      f_best = f_cand;
    } else {
      step *= 0.5;
    }
  }
  return best;
}

}  // namespace ldc

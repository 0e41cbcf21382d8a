// SPDX-License-Identifier: Apache-2.0
// Single line-grid image -> radial lens model (S.-B. Cho's template of straight, parallel,
// perpendicular lines).
#include "calib/lines_calibrator.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <opencv2/core/optim.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "host/util/error.h"
#include "host/util/image_io.h"
#include "host/util/stats.h"
#include "host/util/timing.h"

namespace ldc {
namespace {

using Clock = SteadyClock;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Objective value of a model that cannot correct some points (keeps Nelder-Mead away).
constexpr double kPenalty = 1e100;
/// Terms of the division-form correction of the initial guess (r_d^2, r_d^4, r_d^6).
constexpr int kGuessTerms = 3;

/// Smallest undistorted radius where d r_d / d r_u = 1 + 3 k1 r^2 + 5 k2 r^4 reaches 0 (inf if
/// never).
double fold_radius(double k1, double k2) {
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

/// The inverse of one model with its fold radius precomputed (the objectives invert many points):
/// on [0, fold) r_d(r_u) increases, so a bracketed Newton iteration always converges.
class ChoInverse {
 public:
  explicit ChoInverse(const ChoModel& m)
      : m_(m),
        fold_(fold_radius(m.k1, m.k2)),
        rd_fold_(std::isfinite(fold_) ? cho_distort_radius(m, fold_) : kInf) {}

  bool radius(double r_d, double* r_u) const {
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

  bool point(const cv::Point2d& p, cv::Point2d* u) const {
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

 private:
  ChoModel m_;
  double fold_, rd_fold_;
};

std::string describe_cho(const ChoModel& m) {
  std::ostringstream s;
  s << "centre (" << m.center.x << ", " << m.center.y << "), k1 = " << m.k1 << ", k2 = " << m.k2;
  return s.str();
}

double lambda_min(double a, double b, double c) {
  // Smallest eigenvalue of [[a, b], [b, c]].
  return 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);
}

/// Nelder-Mead objective over normalized parameters (k1 R^2, k2 R^4[, dcx / R, dcy / R]).
class ChoObjective : public cv::MinProblemSolver::Function {
 public:
  ChoObjective(const GroupedLines& lines, const std::vector<BasePoint>& base_points,
               LinesObjective kind, const ChoModel& origin, double radius, bool fit_center)
      : lines_(lines),
        base_points_(base_points),
        kind_(kind),
        origin_(origin),
        radius_(radius),
        fit_center_(fit_center) {}

  int getDims() const override { return fit_center_ ? 4 : 2; }

  double calc(const double* x) const override {
    ++evaluations_;
    return value(model_at(x)) / scale_;
  }

  ChoModel model_at(const double* x) const {
    ChoModel m = origin_;
    m.k1 = x[0] / (radius_ * radius_);
    m.k2 = x[1] / (radius_ * radius_ * radius_ * radius_);
    if (fit_center_) m.center = origin_.center + cv::Point2d(x[2], x[3]) * radius_;
    return m;
  }

  double value(const ChoModel& m) const {
    if (kind_ == LinesObjective::kStraightness) {
      int invalid = 0;
      const double v = straightness_objective(lines_, m, &invalid);
      return invalid > 0 || !std::isfinite(v) ? kPenalty : v;
    }
    const ParallelPerpendicular p = parallel_perpendicular_objective(base_points_, m);
    return p.invalid > 0 || !std::isfinite(p.e) ? kPenalty : p.e;
  }

  void set_scale(double scale) { scale_ = scale; }
  int evaluations() const { return evaluations_; }

 private:
  const GroupedLines& lines_;
  const std::vector<BasePoint>& base_points_;
  LinesObjective kind_;
  ChoModel origin_;
  double radius_;
  bool fit_center_;
  double scale_ = 1.0;
  mutable int evaluations_ = 0;
};

/// Corrected straightness residual of every point of every line (NaN where it cannot be corrected).
std::vector<std::vector<double>> corrected_residuals(const std::vector<GridLine>& lines,
                                                     const ChoModel& m) {
  std::vector<std::vector<double>> out;
  for (const auto& line : lines) {
    std::vector<cv::Point2d> u(line.points.size());
    std::vector<bool> ok(line.points.size());
    const ChoInverse inv(m);
    double n = 0, sx = 0, sy = 0;
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      ok[i] = inv.point(line.points[i], &u[i]);
      if (ok[i]) {
        n += 1;
        sx += u[i].x;
        sy += u[i].y;
      }
    }
    std::vector<double> r(line.points.size(), std::numeric_limits<double>::quiet_NaN());
    if (n >= 2) {
      const cv::Point2d mean(sx / n, sy / n);
      double a = 0, b = 0, c = 0;
      for (std::size_t i = 0; i < u.size(); ++i) {
        if (!ok[i]) continue;
        const cv::Point2d d = u[i] - mean;
        a += d.x * d.x;
        b += d.x * d.y;
        c += d.y * d.y;
      }
      // Normal of the total-least-squares line: eigenvector of the smallest eigenvalue.
      const double l = lambda_min(a, b, c);
      cv::Point2d nrm =
          std::abs(a - l) > std::abs(c - l) ? cv::Point2d(-b, a - l) : cv::Point2d(c - l, -b);
      const double len = std::hypot(nrm.x, nrm.y);
      nrm = len > 0 ? nrm / len : cv::Point2d(0, 1);
      for (std::size_t i = 0; i < u.size(); ++i) {
        if (ok[i]) r[i] = std::abs((u[i] - mean).dot(nrm));
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

/// Drops points whose corrected residual is an outlier of all lines; returns how many.
int remove_outliers(GroupedLines* lines, const ChoModel& m, const LinesCalibrationOptions& o) {
  std::vector<double> all;
  std::vector<std::vector<double>> res[2] = {corrected_residuals(lines->horizontal, m),
                                             corrected_residuals(lines->vertical, m)};
  for (const auto& fam : res) {
    for (const auto& r : fam) {
      for (double v : r) {
        if (std::isfinite(v)) all.push_back(v);
      }
    }
  }
  const double sigma = kMadToSigma * upper_median(all);
  const double limit = std::max(o.outlier_sigma * sigma, o.outlier_min_px);
  int removed = 0;
  std::vector<GridLine>* fams[2] = {&lines->horizontal, &lines->vertical};
  for (int f = 0; f < 2; ++f) {
    std::vector<GridLine> kept;
    for (std::size_t l = 0; l < fams[f]->size(); ++l) {
      GridLine& line = (*fams[f])[l];
      std::vector<cv::Point2d> pts;
      for (std::size_t i = 0; i < line.points.size(); ++i) {
        const double r = res[f][l][i];
        if (std::isfinite(r) && r <= limit) {
          pts.push_back(line.points[i]);
        } else {
          ++removed;
        }
      }
      line.points.swap(pts);
      if (static_cast<int>(line.points.size()) >= o.extract.min_points) {
        kept.push_back(std::move(line));
      } else {
        removed += static_cast<int>(line.points.size());
      }
    }
    fams[f]->swap(kept);
  }
  return removed;
}

GroupedLines correct_lines(const GroupedLines& lines, const ChoModel& m) {
  const ChoInverse inv(m);
  GroupedLines out = lines;
  for (auto* fam : {&out.horizontal, &out.vertical}) {
    for (auto& line : *fam) {
      std::vector<cv::Point2d> pts;
      pts.reserve(line.points.size());
      for (const auto& q : line.points) {
        cv::Point2d u;
        if (inv.point(q, &u)) pts.push_back(u);
      }
      line.points.swap(pts);
    }
  }
  return out;
}

nlohmann::json family_json(const FamilyResiduals& f, bool detail) {
  nlohmann::json j = {
      {"count", f.all.count}, {"max", f.all.max}, {"mean", f.all.mean}, {"rms", f.all.rms}};
  if (detail) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& l : f.lines) {
      lines.push_back({{"index", l.index},
                       {"count", l.stats.count},
                       {"max", l.stats.max},
                       {"mean", l.stats.mean},
                       {"rms", l.stats.rms}});
    }
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : f.points) pts.push_back({p.radius, p.residual});
    j["lines"] = std::move(lines);
    j["radius_residual"] = std::move(pts);
  }
  return j;
}

nlohmann::json residuals_json(const Residuals& r, bool detail) {
  return {{"horizontal", family_json(r.horizontal, detail)},
          {"vertical", family_json(r.vertical, detail)}};
}

nlohmann::json cho_json(const ChoModel& m) {
  return {{"xcenter", m.center.x}, {"ycenter", m.center.y}, {"k1", m.k1}, {"k2", m.k2}};
}

/// "y 31..2130" style extent of a family, for error messages.
std::string family_extent(const std::vector<GridLine>& lines, bool horizontal) {
  if (lines.empty()) return "none";
  double lo = kInf, hi = -kInf;
  std::size_t points = 0;
  for (const auto& l : lines) {
    for (const auto& q : l.points) {
      const double v = horizontal ? q.y : q.x;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    points += l.points.size();
  }
  std::ostringstream s;
  s << points << " points at " << (horizontal ? "y" : "x") << " = " << std::lround(lo) << ".."
    << std::lround(hi);
  return s.str();
}

}  // namespace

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

SlopeGuess initial_guess_from_slopes(const GroupedLines& lines, const cv::Point2d& center,
                                     double max_radius) {
  if (!(max_radius > 0)) throw Error("initial guess: max_radius must be > 0", Error::kUsage);
  const double R = max_radius;
  std::vector<std::array<double, kGuessTerms + 1>> rows;
  int curved_lines = 0;
  for (bool horizontal : {true, false}) {
    for (const auto& line : horizontal ? lines.horizontal : lines.vertical) {
      // A cubic at least (fit_line_poly allows one coefficient per three points): a straight fit
      // of a short curved line would claim it needs no correction.
      if (line.points.size() < 10) continue;
      // Centre-relative, normalized, and transposed for vertical lines: every line is y = P(x).
      std::vector<cv::Point2d> pts;
      pts.reserve(line.points.size());
      for (const auto& q : line.points) {
        const cv::Point2d v = (q - center) / R;
        pts.push_back(horizontal ? v : cv::Point2d(v.y, v.x));
      }
      const LinePoly p = fit_line_poly(pts, true, 5);
      // Base point: the point of the curve nearest the centre (dense search, then golden section).
      const double ext = 0.1 * (p.s_max - p.s_min);
      const double lo = p.s_min - ext, hi = p.s_max + ext;
      constexpr int kSamples = 400;
      double best_s = lo, best_d = kInf;
      for (int i = 0; i <= kSamples; ++i) {
        const double s = lo + (hi - lo) * i / kSamples;
        const double d = s * s + p.at(s) * p.at(s);
        if (d < best_d) {
          best_d = d;
          best_s = s;
        }
      }
      double a = best_s - (hi - lo) / kSamples, b = best_s + (hi - lo) / kSamples;
      for (int it = 0; it < 60; ++it) {
        const double m1 = a + 0.382 * (b - a), m2 = a + 0.618 * (b - a);
        const double d1 = m1 * m1 + p.at(m1) * p.at(m1), d2 = m2 * m2 + p.at(m2) * p.at(m2);
        if (d1 < d2) {
          b = m2;
        } else {
          a = m1;
        }
      }
      const double M = p.slope(0.5 * (a + b));
      constexpr int kPerLine = 24;
      bool curved = false;
      for (int i = 0; i < kPerLine; ++i) {
        const double x = p.s_min + (p.s_max - p.s_min) * (i + 0.5) / kPerLine;
        const double y = p.at(x), m = p.slope(x);
        const double rho = x * x + y * y, drho = 2.0 * (x + y * m);
        const double off = y - M * x, dm = m - M;
        std::array<double, kGuessTerms + 1> row{};
        double rho_j = 1.0;  // rho^(j-1)
        for (int j = 1; j <= kGuessTerms; ++j) {
          row[static_cast<std::size_t>(j - 1)] = dm * rho_j * rho + off * j * rho_j * drho;
          rho_j *= rho;
        }
        row[kGuessTerms] = -dm;
        rows.push_back(row);
        if (std::abs(dm) > 1e-9) curved = true;
      }
      if (curved) ++curved_lines;
    }
  }
  if (curved_lines < 2) {
    throw Error("initial guess: " + std::to_string(curved_lines) +
                    " lines with usable curvature (need 2; the lines are straight or too short)",
                Error::kModel);
  }
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), kGuessTerms);
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    for (int j = 0; j < kGuessTerms; ++j) A(k, j) = rows[i][static_cast<std::size_t>(j)];
    rhs(k) = rows[i][kGuessTerms];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < kGuessTerms)
    throw Error("initial guess: the tangent-slope equations are degenerate", Error::kModel);
  const Eigen::VectorXd c = qr.solve(rhs);
  SlopeGuess g;
  g.equations = static_cast<int>(rows.size());
  g.division.resize(kGuessTerms);
  for (int j = 0; j < kGuessTerms; ++j)
    g.division[static_cast<std::size_t>(j)] = c(j) / std::pow(R, 2.0 * (j + 1));
  // Cho's form about the same centre: r_d / r_u - 1 = k1 r_u^2 + k2 r_u^4 (normalized radii),
  // least squares over distorted radii up to max_radius.
  std::vector<std::array<double, 3>> fit;
  constexpr int kRadii = 200;
  for (int i = 1; i <= kRadii; ++i) {
    const double rd = static_cast<double>(i) / kRadii;
    double gain = 1.0, rho_j = 1.0;
    for (int j = 0; j < kGuessTerms; ++j) {
      rho_j *= rd * rd;
      gain += c(j) * rho_j;
    }
    const double ru = rd * gain;
    if (!(ru > 0)) break;
    fit.push_back({ru * ru, ru * ru * ru * ru, rd / ru - 1.0});
  }
  g.model.center = center;
  if (fit.size() >= 2) {
    Eigen::MatrixXd F(static_cast<Eigen::Index>(fit.size()), 2);
    Eigen::VectorXd t(static_cast<Eigen::Index>(fit.size()));
    for (std::size_t i = 0; i < fit.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      F(k, 0) = fit[i][0];
      F(k, 1) = fit[i][1];
      t(k) = fit[i][2];
    }
    const Eigen::Vector2d k = F.colPivHouseholderQr().solve(t);
    g.model.k1 = k(0) / (R * R);
    g.model.k2 = k(1) / (R * R * R * R);
  }
  return g;
}

std::vector<BasePoint> base_points_from_lines(const GroupedLines& lines, double offset_px) {
  std::vector<std::pair<int, LinePoly>> hp, vp;
  for (const auto& l : lines.horizontal) {
    if (l.points.size() >= 2) hp.emplace_back(l.index, fit_line_poly(l.points, true, 5));
  }
  for (const auto& l : lines.vertical) {
    if (l.points.size() >= 2) vp.emplace_back(l.index, fit_line_poly(l.points, false, 5));
  }
  std::vector<BasePoint> out;
  for (const auto& [row, P] : hp) {
    for (const auto& [col, Q] : vp) {
      double x = Q.at(P.at(Q.at(0.5 * (Q.s_min + Q.s_max))));
      double y = P.at(x);
      bool converged = false;
      for (int it = 0; it < 50; ++it) {
        const double nx = Q.at(y);
        const double ny = P.at(nx);
        const double d = std::abs(nx - x) + std::abs(ny - y);
        x = nx;
        y = ny;
        if (d < 1e-9) {
          converged = true;
          break;
        }
      }
      if (!converged) continue;
      if (x - offset_px < P.s_min || x + offset_px > P.s_max) continue;
      if (y - offset_px < Q.s_min || y + offset_px > Q.s_max) continue;
      BasePoint b;
      b.row = row;
      b.col = col;
      b.base = {x, y};
      b.left = P.point(x - offset_px);
      b.right = P.point(x + offset_px);
      b.up = Q.point(y - offset_px);
      b.down = Q.point(y + offset_px);
      out.push_back(b);
    }
  }
  return out;
}

double straightness_objective(const GroupedLines& lines, const ChoModel& m, int* invalid) {
  const ChoInverse inv(m);
  int bad = 0;
  double sum = 0, count = 0, ru2 = 0, rd2 = 0;
  std::vector<cv::Point2d> u;
  for (const auto* fam : {&lines.horizontal, &lines.vertical}) {
    for (const auto& line : *fam) {
      u.clear();
      double sx = 0, sy = 0;
      for (const auto& q : line.points) {
        cv::Point2d c;
        if (!inv.point(q, &c)) {
          ++bad;
          continue;
        }
        u.push_back(c);
        sx += c.x;
        sy += c.y;
        const cv::Point2d vd = q - m.center, vu = c - m.center;
        rd2 += vd.dot(vd);
        ru2 += vu.dot(vu);
      }
      if (u.size() < 2) continue;
      const double n = static_cast<double>(u.size());
      const cv::Point2d mean(sx / n, sy / n);
      double a = 0, b = 0, c = 0;
      for (const auto& p : u) {
        const cv::Point2d d = p - mean;
        a += d.x * d.x;
        b += d.x * d.y;
        c += d.y * d.y;
      }
      sum += std::max(0.0, lambda_min(a, b, c));
      count += n;
    }
  }
  if (invalid) *invalid = bad;
  if (count <= 0 || !(ru2 > 0) || !(rd2 > 0)) return kInf;
  return sum / count / (ru2 / rd2);
}

ParallelPerpendicular parallel_perpendicular_objective(const std::vector<BasePoint>& points,
                                                       const ChoModel& m) {
  const ChoInverse inv(m);
  ParallelPerpendicular out;
  double th[3] = {0, 0, 0}, tv[3] = {0, 0, 0}, e2 = 0;
  int n = 0;
  for (const BasePoint& b : points) {
    cv::Point2d l, r, u, d;
    if (!inv.point(b.left, &l) || !inv.point(b.right, &r) || !inv.point(b.up, &u) ||
        !inv.point(b.down, &d)) {
      ++out.invalid;
      continue;
    }
    cv::Point2d h = r - l, v = d - u;
    const double lh = std::hypot(h.x, h.y), lv = std::hypot(v.x, v.y);
    if (!(lh > 0) || !(lv > 0)) {
      ++out.invalid;
      continue;
    }
    h /= lh;
    v /= lv;
    th[0] += h.x * h.x;
    th[1] += h.x * h.y;
    th[2] += h.y * h.y;
    tv[0] += v.x * v.x;
    tv[1] += v.x * v.y;
    tv[2] += v.y * v.y;
    const double c = h.dot(v);
    e2 += c * c;
    ++n;
  }
  if (n == 0) {
    out.e = out.e1 = out.e2 = kInf;
    return out;
  }
  const double dn = n;
  out.e1 = 0.5 * (std::max(0.0, lambda_min(th[0] / dn, th[1] / dn, th[2] / dn)) +
                  std::max(0.0, lambda_min(tv[0] / dn, tv[1] / dn, tv[2] / dn)));
  out.e2 = e2 / dn;
  out.e = 0.5 * (out.e1 + out.e2);
  return out;
}

std::string lines_objective_name(LinesObjective objective) {
  return objective == LinesObjective::kStraightness ? "straight" : "parallel";
}

LinesObjective parse_lines_objective(const std::string& name) {
  if (name == "straight") return LinesObjective::kStraightness;
  if (name == "parallel") return LinesObjective::kParallelPerpendicular;
  throw Error("--objective must be straight or parallel, not '" + name + "'", Error::kUsage);
}

LinesFit fit_cho_model(const GroupedLines& lines, const std::vector<BasePoint>& base_points,
                       const ChoModel& initial, double norm_radius, const LinesFitOptions& o) {
  if (!(norm_radius > 0)) throw Error("lines fit: norm_radius must be > 0", Error::kUsage);
  auto objective = cv::makePtr<ChoObjective>(lines, base_points, o.objective, initial, norm_radius,
                                             o.fit_center);
  LinesFit fit;
  fit.initial = initial;
  fit.objective_initial = objective->value(initial);
  if (!(fit.objective_initial < kPenalty)) {
    throw Error("lines fit: the " + lines_objective_name(o.objective) +
                    " objective cannot be evaluated at the initial model (" +
                    describe_cho(initial) + "): it cannot correct every point",
                Error::kModel);
  }
  objective->set_scale(fit.objective_initial > 0 ? fit.objective_initial : 1.0);
  const int dims = objective->getDims();
  const double R2 = norm_radius * norm_radius;
  cv::Mat best(1, dims, CV_64F, cv::Scalar(0));
  best.at<double>(0) = initial.k1 * R2;
  best.at<double>(1) = initial.k2 * R2 * R2;
  cv::Mat step(1, dims, CV_64F, cv::Scalar(0.02));
  step.at<double>(0) = std::max(0.01, 0.25 * std::abs(best.at<double>(0)));
  step.at<double>(1) = std::max(0.01, 0.25 * std::abs(best.at<double>(1)));
  double f_best = objective->calc(best.ptr<double>());
  const cv::TermCriteria term(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                              std::max(1, o.max_evaluations), o.tolerance);
  for (int run = 0; run <= std::max(0, o.restarts); ++run) {
    cv::Ptr<cv::DownhillSolver> solver = cv::DownhillSolver::create(objective, step, term);
    cv::Mat x = best.clone();
    const double f = solver->minimize(x);
    ++fit.runs;
    const bool improved = f < f_best - 1e-12 * std::abs(f_best);
    if (f < f_best) {
      f_best = f;
      best = x.clone();
    }
    if (!improved && run > 0) break;
    step *= 0.25;
  }
  fit.model = objective->model_at(best.ptr<double>());
  fit.objective_final = objective->value(fit.model);
  fit.evaluations = objective->evaluations();
  return fit;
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
  const double fold = fold_radius(m.k1, m.k2);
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

nlohmann::json lines_options_json(const LinesCalibrationOptions& o) {
  const LineExtractOptions& e = o.extract;
  nlohmann::json j = {
      {"extract",
       {{"polarity", line_polarity_name(e.polarity)},
        {"pitch_px", e.pitch_px},
        {"width_px", e.width_px},
        {"sigma_px", e.sigma_px},
        {"step_px", e.step_px},
        {"threshold", e.threshold},
        {"crossing_margin", e.crossing_margin},
        {"max_gap", e.max_gap},
        {"accepted_ratio", e.accepted_ratio},
        {"min_points", e.min_points},
        {"poly_degree", e.poly_degree},
        {"residual_px", e.residual_px}}},
      {"fit",
       {{"objective", lines_objective_name(o.fit.objective)},
        {"fit_center", o.fit.fit_center},
        {"max_evaluations", o.fit.max_evaluations},
        {"tolerance", o.fit.tolerance},
        {"restarts", o.fit.restarts}}},
      {"base_offset", o.base_offset},
      {"outlier_sigma", o.outlier_sigma},
      {"outlier_min_px", o.outlier_min_px},
      {"outlier_passes", o.outlier_passes},
      {"min_lines", o.min_lines},
      {"min_base_points", o.min_base_points},
  };
  j["center"] =
      o.center ? nlohmann::json::array({o.center->x, o.center->y}) : nlohmann::json("auto");
  return j;
}

LinesCalibration calibrate_lines(const cv::Mat& image, const LinesCalibrationOptions& o,
                                 const std::string& source) {
  const std::string name = source.empty() ? std::string("line pattern") : source;
  if (image.empty()) throw Error(name + ": empty image", Error::kInput);
  const auto t_start = Clock::now();
  LinesCalibration out;
  out.source = source;
  const int w = image.cols, h = image.rows;

  try {
    out.extraction = extract_lines(image, o.extract);
  } catch (const Error& e) {
    throw Error(name + ": " + e.what(), e.code());
  }
  out.timing.extract = ms_since(t_start);
  out.lines = out.extraction.lines;
  const auto nh = static_cast<int>(out.lines.horizontal.size());
  const auto nv = static_cast<int>(out.lines.vertical.size());
  if (nh < o.min_lines || nv < o.min_lines) {
    std::ostringstream s;
    s << name << ": found " << nh << " horizontal lines ("
      << family_extent(out.lines.horizontal, true) << ") and " << nv << " vertical lines ("
      << family_extent(out.lines.vertical, false) << "), need at least " << o.min_lines
      << " of each (" << out.extraction.describe() << ")";
    throw Error(s.str(), Error::kInput);
  }

  // Starting centre.
  const cv::Point2d image_centre(0.5 * (w - 1), 0.5 * (h - 1));
  if (o.center) {
    out.start_center = *o.center;
    out.start_center_source = "user";
  } else {
    out.start_center = image_centre;
    out.start_center_source = "image";
    try {
      const cv::Point2d c = find_center_coarse(out.lines);
      if (c.x >= 0 && c.x <= w - 1 && c.y >= 0 && c.y <= h - 1) {
        out.start_center = c;
        out.start_center_source = "coarse";
      }
    } catch (const Error&) {
      // No usable curvature trend: the image centre stays.
    }
  }
  const double norm_radius = 0.5 * std::hypot(w, h);
  const double offset = o.base_offset * out.lines.pitch;

  auto t = Clock::now();
  try {
    out.guess = initial_guess_from_slopes(out.lines, out.start_center,
                                          max_corner_radius(out.start_center, w, h));
  } catch (const Error&) {
    out.guess = SlopeGuess{};
    out.guess.model.center = out.start_center;
  }
  out.timing.guess = ms_since(t);

  ChoModel start = out.guess.model;
  for (int pass = 0;; ++pass) {
    out.base_points = base_points_from_lines(out.lines, offset);
    if (o.fit.objective == LinesObjective::kParallelPerpendicular &&
        static_cast<int>(out.base_points.size()) < o.min_base_points) {
      std::ostringstream s;
      s << name << ": " << out.base_points.size() << " base points (line crossings with positions "
        << offset << " px either side on both lines), need at least " << o.min_base_points << " ("
        << out.extraction.describe() << ")";
      throw Error(s.str(), Error::kInput);
    }
    t = Clock::now();
    try {
      out.fit = fit_cho_model(out.lines, out.base_points, start, norm_radius, o.fit);
    } catch (const Error& e) {
      throw Error(name + ": " + e.what(), e.code());
    }
    out.timing.fit += ms_since(t);
    start = out.fit.model;
    if (o.outlier_sigma <= 0 || pass >= o.outlier_passes) break;
    const int removed = remove_outliers(&out.lines, out.fit.model, o);
    out.outliers_removed += removed;
    if (removed == 0) break;
    if (static_cast<int>(out.lines.horizontal.size()) < o.min_lines ||
        static_cast<int>(out.lines.vertical.size()) < o.min_lines) {
      std::ostringstream s;
      s << name << ": after removing " << out.outliers_removed << " outlier points, "
        << out.lines.horizontal.size() << " horizontal and " << out.lines.vertical.size()
        << " vertical lines remain, need at least " << o.min_lines << " of each";
      throw Error(s.str(), Error::kInput);
    }
  }
  out.model = out.fit.model;
  out.monotonic = check_cho_model(out.model, w, h, name);

  out.before = straightness_residuals(out.lines, out.model.center);
  out.after = straightness_residuals(correct_lines(out.lines, out.model), out.model.center);
  out.straightness_rms = std::sqrt(straightness_objective(out.lines, out.model));
  out.parallel = parallel_perpendicular_objective(out.base_points, out.model);
  out.timing.total = ms_since(t_start);

  out.lens = cho_to_lens(out.model, w, h);
  out.lens.provenance = {
      {"calibrator", "ldc calibrate lines"},
      {"method",
       "single line-grid image, S.-B. Cho's straight/parallel/perpendicular line template: "
       "r_d = r_u (1 + k1 r_u^2 + k2 r_u^4)"},
      {"source", source},
      {"image", {{"width", w}, {"height", h}}},
      {"settings", lines_options_json(o)},
      {"objective", lines_objective_name(o.fit.objective)},
      {"cho", cho_json(out.model)},
      {"initial_guess", cho_json(out.guess.model)},
      {"center_start",
       {{"x", out.start_center.x}, {"y", out.start_center.y}, {"from", out.start_center_source}}},
      {"lines",
       {{"horizontal", out.lines.horizontal.size()},
        {"vertical", out.lines.vertical.size()},
        {"pitch_px", out.lines.pitch}}},
      {"base_points", out.base_points.size()},
      {"outliers_removed", out.outliers_removed},
      {"residuals_px",
       {{"before", residuals_json(out.before, false)},
        {"after", residuals_json(out.after, false)}}},
      {"straightness_rms_px", out.straightness_rms},
      {"parallel_perpendicular",
       {{"e", out.parallel.e}, {"e1", out.parallel.e1}, {"e2", out.parallel.e2}}},
  };
  return out;
}

LinesCalibration calibrate_lines_file(const std::string& path,
                                      const LinesCalibrationOptions& options) {
  check_image_file(path);
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot read the image (" + e.what() + ")", Error::kInput);
  }
  if (image.empty())
    throw Error(path + ": cannot read the image (missing or not an image)", Error::kInput);
  return calibrate_lines(image, options, path);
}

nlohmann::json lines_report(const LinesCalibration& c, const LinesCalibrationOptions& options) {
  const LineExtraction& e = c.extraction;
  nlohmann::json lines = nlohmann::json::array();
  for (bool horizontal : {true, false}) {
    for (const auto& l : horizontal ? c.lines.horizontal : c.lines.vertical) {
      lines.push_back({{"family", horizontal ? "horizontal" : "vertical"},
                       {"index", l.index},
                       {"points", l.points.size()}});
    }
  }
  return {
      {"format", "ldc-lines-report"},
      {"version", kLinesReportVersion},
      {"source", c.source},
      {"image", {{"width", c.lens.image_width}, {"height", c.lens.image_height}}},
      {"settings", lines_options_json(options)},
      {"extraction",
       {{"polarity", line_polarity_name(e.polarity)},
        {"pitch_horizontal_px", e.pitch_horizontal},
        {"pitch_vertical_px", e.pitch_vertical},
        {"width_px", e.width},
        {"sigma_px", e.sigma},
        {"step_px", e.step},
        {"candidates",
         {{"horizontal", e.candidates_horizontal}, {"vertical", e.candidates_vertical}}},
        {"chains", {{"horizontal", e.chains_horizontal}, {"vertical", e.chains_vertical}}},
        {"dropped_short", e.dropped_short},
        {"outliers_removed", e.outliers_removed},
        {"horizontal_lines", e.lines.horizontal.size()},
        {"vertical_lines", e.lines.vertical.size()}}},
      {"lines", lines},
      {"outliers_removed", c.outliers_removed},
      {"base_points", c.base_points.size()},
      {"center",
       {{"start", {c.start_center.x, c.start_center.y}},
        {"start_from", c.start_center_source},
        {"final", {c.model.center.x, c.model.center.y}}}},
      {"initial_guess",
       {{"model", cho_json(c.guess.model)},
        {"division", c.guess.division},
        {"equations", c.guess.equations}}},
      {"fit",
       {{"objective", lines_objective_name(options.fit.objective)},
        {"objective_initial", c.fit.objective_initial},
        {"objective_final", c.fit.objective_final},
        {"evaluations", c.fit.evaluations},
        {"runs", c.fit.runs}}},
      {"model", cho_json(c.model)},
      {"radial", c.lens.radial},
      {"monotonic", {{"ok", c.monotonic.ok}, {"max_radius_used_px", c.monotonic.max_radius_used}}},
      {"straightness_rms_px", c.straightness_rms},
      {"parallel_perpendicular",
       {{"e", c.parallel.e}, {"e1", c.parallel.e1}, {"e2", c.parallel.e2}}},
      {"residuals_px",
       {{"before", residuals_json(c.before, true)}, {"after", residuals_json(c.after, true)}}},
      {"timing_ms",
       {{"extract", c.timing.extract},
        {"guess", c.timing.guess},
        {"fit", c.timing.fit},
        {"total", c.timing.total}}},
  };
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Fitting Cho's model to grouped lines: the linear initial guess from tangent slopes, base points,
// the straightness and parallel/perpendicular objectives, and the Nelder-Mead refinement.
#include "calib/lines_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <opencv2/core/optim.hpp>
#include <utility>

#include "calib/lines_extract.h"
#include "host/util/error.h"

namespace ldc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Objective value of a model that cannot correct some points (keeps Nelder-Mead away).
constexpr double kPenalty = 1e100;
/// Terms of the division-form correction of the initial guess (r_d^2, r_d^4, r_d^6).
constexpr int kGuessTerms = 3;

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

}  // namespace

double lambda_min(double a, double b, double c) {
  // Smallest eigenvalue of [[a, b], [b, c]].
  return 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);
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
  return enum_name(kLinesObjectiveNames, objective);
}

LinesObjective parse_lines_objective(const std::string& name) {
  return enum_from_name(kLinesObjectiveNames, name, "objective");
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

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Dot grid -> grouped horizontal and vertical lines: slope, tracing, parabola fit, residual dots.
#include "calib/line_grouping.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <numeric>
#include <sstream>

#include "calib/dots_detect.h"
#include "host/util/stats.h"

namespace ldc {
namespace {

// Running and across-line coordinates of p for a family, relative to origin.
inline double run_of(const cv::Point2d& p, bool horizontal, const cv::Point2d& o) {
  return horizontal ? p.x - o.x : p.y - o.y;
}
inline double across_of(const cv::Point2d& p, bool horizontal, const cv::Point2d& o) {
  return horizontal ? p.y - o.y : p.x - o.x;
}

cv::Point2d cloud_centre(const std::vector<cv::Point2d>& points) {
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
}

}  // namespace

Parabola fit_parabola(const std::vector<cv::Point2d>& points, bool horizontal,
                      const cv::Point2d& origin) {
  Parabola p;
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n == 0) return p;
  if (n == 1) {
    p.c = across_of(points[0], horizontal, origin);
    return p;
  }
  const int order = n >= 3 ? 2 : 1;
  // Scale the running coordinate to about [-1, 1] for conditioning; unscale the result.
  double scale = 0;
  for (const auto& q : points) scale = std::max(scale, std::abs(run_of(q, horizontal, origin)));
  scale = std::max(scale, 1.0);
  Eigen::MatrixXd a(n, order + 1);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& q = points[static_cast<std::size_t>(i)];
    const double t = run_of(q, horizontal, origin) / scale;
    double tp = 1;
    for (int k = 0; k <= order; ++k) {
      a(i, k) = tp;
      tp *= t;
    }
    v(i) = across_of(q, horizontal, origin);
  }
  const Eigen::VectorXd x = a.colPivHouseholderQr().solve(v);
  p.c = x(0);
  p.b = x(1) / scale;
  if (order == 2) p.a = x(2) / (scale * scale);
  return p;
}

double parabola_residual(const Parabola& parabola, const cv::Point2d& p, bool horizontal,
                         const cv::Point2d& origin) {
  return std::abs(across_of(p, horizontal, origin) - parabola.at(run_of(p, horizontal, origin)));
}

bool estimate_slopes(const std::vector<cv::Point2d>& points, double pitch, double* hor_slope,
                     double* ver_slope) {
  if (points.size() < 4 || pitch <= 0) return false;
  const cv::Point2d c = cloud_centre(points);
  // The central part of the target (curvature bends the outer lines).
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const double half_w = 0.25 * (x1 - x0), half_h = 0.25 * (y1 - y0);
  const PointIndex index(points, pitch);
  std::complex<double> sh(0, 0), sv(0, 0);
  int nh = 0, nv = 0;
  for (int pass = 0; pass < 2 && (nh < 8 || nv < 8); ++pass) {
    sh = sv = {0, 0};
    nh = nv = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const cv::Point2d& p = points[i];
      if (pass == 0 && (std::abs(p.x - c.x) > half_w || std::abs(p.y - c.y) > half_h)) continue;
      index.for_each_within(p, 1.25 * pitch, [&](int j) {
        const cv::Point2d d = points[static_cast<std::size_t>(j)] - p;
        const double len = std::hypot(d.x, d.y);
        if (len < 0.5 * pitch) return;
        const std::complex<double> z = std::polar(1.0, 2.0 * std::atan2(d.y, d.x));
        if (std::abs(d.x) >= std::abs(d.y)) {
          sh += z;
          ++nh;
        } else {
          sv += z;
          ++nv;
        }
      });
    }
  }
  if (nh < 2 || nv < 2) return false;
  const double th = 0.5 * std::arg(sh);  // in (-pi/2, pi/2], near 0
  double tv = 0.5 * std::arg(sv);        // near +-pi/2
  if (tv < 0) tv += CV_PI;
  *hor_slope = std::tan(th);
  *ver_slope = std::cos(tv) / std::sin(tv);
  return true;
}

std::vector<int> index_lines(const std::vector<double>& positions) {
  std::vector<int> idx(positions.size(), 0);
  if (positions.size() < 2) return idx;
  std::vector<double> gaps;
  for (std::size_t k = 1; k < positions.size(); ++k)
    gaps.push_back(positions[k] - positions[k - 1]);
  for (std::size_t k = 1; k < positions.size(); ++k) {
    const std::size_t g = k - 1;
    std::vector<double> near;
    for (std::size_t m = g >= 3 ? g - 3 : 0; m < std::min(gaps.size(), g + 4); ++m) {
      if (m != g) near.push_back(gaps[m]);
    }
    const double local = near.empty() ? gaps[g] : upper_median(near);
    const int inc = local > 0 ? std::max(1, static_cast<int>(std::lround(gaps[g] / local))) : 1;
    idx[k] = idx[k - 1] + inc;
  }
  return idx;
}

int remove_residual_dots(std::vector<GridLine>* lines, bool horizontal, double residual_px) {
  if (residual_px <= 0) return 0;
  int removed = 0;
  std::vector<GridLine> kept;
  for (auto& line : *lines) {
    auto& pts = line.points;
    while (pts.size() >= 3) {
      const cv::Point2d o = pts[pts.size() / 2];
      const Parabola p = fit_parabola(pts, horizontal, o);
      std::size_t worst = 0;
      double worst_r = -1;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const double r = parabola_residual(p, pts[i], horizontal, o);
        if (r > worst_r) {
          worst_r = r;
          worst = i;
        }
      }
      if (worst_r <= residual_px) break;
      pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(worst));
      ++removed;
    }
    if (pts.size() >= 3) {
      kept.push_back(std::move(line));
    } else {
      removed += static_cast<int>(pts.size());
    }
  }
  lines->swap(kept);
  return removed;
}

namespace {

// Traces the lines of one family. `dir` is the unit direction of the family at the centre.
std::vector<GridLine> trace_family(const std::vector<cv::Point2d>& pts, const PointIndex& index,
                                   double pitch, const cv::Point2d& dir, bool horizontal,
                                   const LineGroupingOptions& opt) {
  const cv::Point2d centre = cloud_centre(pts);
  std::vector<int> order(pts.size());
  std::iota(order.begin(), order.end(), 0);
  // Seeds nearest the middle of the target (across the family) first, so lines grow outwards.
  std::vector<double> key(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) key[i] = std::abs((pts[i] - centre).dot(dir));
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
  });
  std::vector<int> owner(pts.size(), -1);
  std::vector<std::vector<int>> traced;
  const double cos_limit = std::cos(30.0 * CV_PI / 180.0);

  // First step from point i along +-dir: the nearest neighbour within 30 degrees.
  auto first_step = [&](int i, const cv::Point2d& d) {
    const cv::Point2d& p = pts[static_cast<std::size_t>(i)];
    cv::Point2d best = d * pitch;
    double best_len = 1e300;
    index.for_each_within(p, 1.6 * pitch, [&](int j) {
      const cv::Point2d v = pts[static_cast<std::size_t>(j)] - p;
      const double len = std::hypot(v.x, v.y);
      if (len < 0.4 * pitch || v.dot(d) < cos_limit * len) return;
      if (len < best_len) {
        best_len = len;
        best = v;
      }
    });
    return best;
  };

  for (int seed : order) {
    if (owner[static_cast<std::size_t>(seed)] >= 0) continue;
    const int id = static_cast<int>(traced.size());
    owner[static_cast<std::size_t>(seed)] = id;
    std::vector<int> back, fwd;
    for (int sign : {1, -1}) {
      std::vector<int>& out = sign > 0 ? fwd : back;
      cv::Point2d step = first_step(seed, dir * sign);
      cv::Point2d last = pts[static_cast<std::size_t>(seed)];
      cv::Point2d cur = last;
      int misses = 0;
      while (true) {
        const cv::Point2d pred = cur + step;
        const double step_len = std::hypot(step.x, step.y);
        const double radius = opt.search_ratio * step_len;
        int found = -1;
        double found_d = radius;
        index.for_each_within(pred, radius, [&](int j) {
          if (owner[static_cast<std::size_t>(j)] >= 0) return;
          const double d = cv::norm(pts[static_cast<std::size_t>(j)] - pred);
          if (d <= found_d) {
            found_d = d;
            found = j;
          }
        });
        if (found < 0) {
          if (++misses > opt.max_missing) break;
          cur = pred;
          continue;
        }
        const cv::Point2d p = pts[static_cast<std::size_t>(found)];
        step = (p - last) / static_cast<double>(misses + 1);
        last = cur = p;
        misses = 0;
        owner[static_cast<std::size_t>(found)] = id;
        out.push_back(found);
      }
    }
    std::vector<int> line(back.rbegin(), back.rend());
    line.push_back(seed);
    line.insert(line.end(), fwd.begin(), fwd.end());
    traced.push_back(std::move(line));
  }

  std::size_t longest = 0;
  for (const auto& l : traced) longest = std::max(longest, l.size());
  const auto min_len = std::max<std::size_t>(
      3, static_cast<std::size_t>(std::ceil(opt.accepted_ratio * static_cast<double>(longest))));
  struct Candidate {
    GridLine line;
    double position;
    double t0, t1;
  };
  std::vector<Candidate> cands;
  for (const auto& l : traced) {
    if (l.size() < min_len) continue;
    Candidate c;
    for (int i : l) c.line.points.push_back(pts[static_cast<std::size_t>(i)]);
    c.position = fit_parabola(c.line.points, horizontal, centre).c;
    c.t0 = run_of(c.line.points.front(), horizontal, centre);
    c.t1 = run_of(c.line.points.back(), horizontal, centre);
    if (c.t0 > c.t1) {
      std::reverse(c.line.points.begin(), c.line.points.end());
      std::swap(c.t0, c.t1);
    }
    cands.push_back(std::move(c));
  }
  std::sort(cands.begin(), cands.end(),
            [](const Candidate& a, const Candidate& b) { return a.position < b.position; });

  // Two pieces of one line (broken by a long gap) have about the same position: join them when
  // they do not overlap, else keep the longer.
  std::vector<Candidate> merged;
  for (auto& c : cands) {
    if (!merged.empty() && c.position - merged.back().position < 0.5 * pitch) {
      Candidate& m = merged.back();
      if (c.t0 > m.t1 || c.t1 < m.t0) {
        auto& mp = m.line.points;
        mp.insert(mp.end(), c.line.points.begin(), c.line.points.end());
        std::sort(mp.begin(), mp.end(), [&](const cv::Point2d& a, const cv::Point2d& b) {
          return run_of(a, horizontal, centre) < run_of(b, horizontal, centre);
        });
        m.t0 = std::min(m.t0, c.t0);
        m.t1 = std::max(m.t1, c.t1);
        m.position = fit_parabola(mp, horizontal, centre).c;
      } else if (c.line.points.size() > m.line.points.size()) {
        m = std::move(c);
      }
      continue;
    }
    merged.push_back(std::move(c));
  }

  std::vector<double> positions;
  for (const auto& c : merged) positions.push_back(c.position);
  const std::vector<int> idx = index_lines(positions);
  std::vector<GridLine> lines;
  for (std::size_t k = 0; k < merged.size(); ++k) {
    merged[k].line.index = idx[k];
    lines.push_back(std::move(merged[k].line));
  }
  return lines;
}

}  // namespace

GroupedLines group_lines(const std::vector<cv::Point2d>& points, double pitch,
                         const LineGroupingOptions& options) {
  GroupedLines out;
  if (points.size() < 4) return out;
  if (pitch <= 0) pitch = median_nearest_distance(points);
  out.pitch = pitch;
  if (pitch <= 0 || !estimate_slopes(points, pitch, &out.hor_slope, &out.ver_slope)) return out;
  const PointIndex index(points, pitch);
  const double nh = std::hypot(1.0, out.hor_slope), nv = std::hypot(1.0, out.ver_slope);
  out.horizontal =
      trace_family(points, index, pitch, {1.0 / nh, out.hor_slope / nh}, true, options);
  out.vertical = trace_family(points, index, pitch, {out.ver_slope / nv, 1.0 / nv}, false, options);
  remove_residual_dots(&out.horizontal, true, options.residual_px);
  remove_residual_dots(&out.vertical, false, options.residual_px);
  return out;
}

std::string describe_lines(const GroupedLines& lines) {
  auto family = [](const std::vector<GridLine>& f, const char* name) {
    std::ostringstream s;
    std::size_t lo = 0, hi = 0;
    for (const auto& l : f) {
      lo = lo == 0 ? l.points.size() : std::min(lo, l.points.size());
      hi = std::max(hi, l.points.size());
    }
    s << f.size() << " " << name << " lines";
    if (!f.empty()) s << " (" << lo << ".." << hi << " points)";
    return s.str();
  };
  return family(lines.horizontal, "horizontal") + ", " + family(lines.vertical, "vertical");
}

}  // namespace ldc

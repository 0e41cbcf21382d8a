// SPDX-License-Identifier: Apache-2.0
// Line-grid image -> sub-pixel points grouped into near-horizontal and near-vertical lines.
#include "calib/lines_extract.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "host/util/error.h"
#include "host/util/stats.h"

namespace ldc {

double LinePoly::at(double s) const {
  const double t = (s - s_mid) / s_half;
  double v = 0;
  for (std::size_t i = coef.size(); i-- > 0;) v = v * t + coef[i];
  return v;
}

double LinePoly::slope(double s) const {
  const double t = (s - s_mid) / s_half;
  double v = 0;
  for (std::size_t i = coef.size(); i-- > 1;) v = v * t + static_cast<double>(i) * coef[i];
  return v / s_half;
}

cv::Point2d LinePoly::point(double s) const {
  return horizontal ? cv::Point2d(s, at(s)) : cv::Point2d(at(s), s);
}

LinePoly fit_line_poly(const std::vector<cv::Point2d>& points, bool horizontal, int degree) {
  if (points.size() < 2) throw Error("line polynomial: need at least 2 points", Error::kModel);
  LinePoly p;
  p.horizontal = horizontal;
  p.s_min = std::numeric_limits<double>::infinity();
  p.s_max = -p.s_min;
  for (const auto& q : points) {
    const double s = horizontal ? q.x : q.y;
    p.s_min = std::min(p.s_min, s);
    p.s_max = std::max(p.s_max, s);
  }
  p.s_mid = 0.5 * (p.s_min + p.s_max);
  p.s_half = std::max(0.5 * (p.s_max - p.s_min), 1.0);
  // At most one coefficient per three points, and never more than the points can determine.
  const int n = static_cast<int>(points.size());
  const int deg = std::max(0, std::min({degree, (n - 1) / 3 > 0 ? (n - 1) / 3 : 1, n - 1}));
  Eigen::MatrixXd a(n, deg + 1);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    const cv::Point2d& q = points[static_cast<std::size_t>(i)];
    const double t = ((horizontal ? q.x : q.y) - p.s_mid) / p.s_half;
    double tp = 1;
    for (int j = 0; j <= deg; ++j) {
      a(i, j) = tp;
      tp *= t;
    }
    b(i) = horizontal ? q.y : q.x;
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  p.coef.assign(c.data(), c.data() + c.size());
  return p;
}

std::string line_polarity_name(LinePolarity polarity) {
  return enum_name(kLinePolarityNames, polarity);
}

LinePolarity line_polarity_from_name(const std::string& name) {
  return enum_from_name(kLinePolarityNames, name, "polarity");
}

std::string LineExtraction::describe() const {
  std::ostringstream s;
  s << line_polarity_name(polarity) << " lines in a " << width_px << "x" << height_px
    << " image, pitch " << pitch_horizontal << " (horizontal) / " << pitch_vertical
    << " (vertical) px, width " << width << " px, ridge sigma " << sigma << " px (along the line "
    << along_sigma << " px), sampled every " << step << " px; " << candidates_horizontal << " / "
    << candidates_vertical << " ridge points, " << chains_horizontal << " / " << chains_vertical
    << " traced chains, " << dropped_short << " short chains dropped, " << outliers_removed
    << " outlier points removed; " << describe_lines(lines);
  return s.str();
}

namespace {

/// A ridge point: running coordinate s (along the line), across coordinate a, ridge response.
struct Candidate {
  double s = 0, a = 0, strength = 0;
};

using Chain = std::vector<Candidate>;

cv::Mat to_gray_float(const cv::Mat& image) {
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  } else if (image.channels() == 1) {
    gray = image;
  } else {
    throw Error(
        "line extraction: unsupported image with " + std::to_string(image.channels()) + " channels",
        Error::kInput);
  }
  cv::Mat f;
  gray.convertTo(f, CV_32F);
  return f;
}

/// Percentiles (q in [0, 1]) of a float image, from a regular subsample of at most ~1M pixels.
std::vector<double> percentiles(const cv::Mat& f, const std::vector<double>& qs) {
  const std::size_t total = f.total();
  const std::size_t stride = std::max<std::size_t>(1, total / 1000000);
  std::vector<float> v;
  v.reserve(total / stride + 1);
  const auto* data = f.ptr<float>(0);
  for (std::size_t i = 0; i < total; i += stride) v.push_back(data[i]);
  std::vector<double> out;
  for (double q : qs) {
    const auto k =
        static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    out.push_back(v[k]);
  }
  return out;
}

/// Runs of line pixels (normalized value >= 0.5) across the lines of one family: down central
/// columns (horizontal lines, down_columns) or along central rows. Averages 3 pixels along the
/// line against noise. Returns the median run spacing (pitch) and run width; false if there are
/// fewer than 4 spacings.
bool measure_runs(const cv::Mat& n0, bool down_columns, double* pitch, double* width,
                  int* profiles) {
  const int len = down_columns ? n0.rows : n0.cols;
  const int across = down_columns ? n0.cols : n0.rows;
  constexpr int kProfiles = 41;
  std::vector<double> spacings, widths;
  *profiles = 0;
  std::vector<double> p(static_cast<std::size_t>(len));
  for (int k = 0; k < kProfiles; ++k) {
    const int c = across / 4 + static_cast<int>(std::lround((across / 2.0) * k / (kProfiles - 1)));
    if (c < 1 || c > across - 2) continue;
    int above = 0;
    for (int i = 0; i < len; ++i) {
      double sum = 0;
      for (int d = -1; d <= 1; ++d) {
        sum += down_columns ? n0.at<float>(i, c + d) : n0.at<float>(c + d, i);
      }
      p[static_cast<std::size_t>(i)] = sum / 3.0;
      if (p[static_cast<std::size_t>(i)] >= 0.5) ++above;
    }
    if (above > 0.4 * len) continue;  // running along a line of the other family
    ++*profiles;
    double last_centre = std::numeric_limits<double>::quiet_NaN();
    int i = 1;
    while (i < len - 1) {
      if (p[static_cast<std::size_t>(i)] < 0.5) {
        ++i;
        continue;
      }
      const int i0 = i;
      while (i < len - 1 && p[static_cast<std::size_t>(i)] >= 0.5) ++i;
      const int i1 = i - 1;
      if (i >= len - 1) break;  // touches the end
      const double lo = p[static_cast<std::size_t>(i0 - 1)], l0 = p[static_cast<std::size_t>(i0)];
      const double hi = p[static_cast<std::size_t>(i1 + 1)], h0 = p[static_cast<std::size_t>(i1)];
      const double e0 = i0 - (l0 - 0.5) / std::max(l0 - lo, 1e-6);
      const double e1 = i1 + (h0 - 0.5) / std::max(h0 - hi, 1e-6);
      const double centre = 0.5 * (e0 + e1);
      widths.push_back(e1 - e0);
      if (std::isfinite(last_centre)) spacings.push_back(centre - last_centre);
      last_centre = centre;
    }
  }
  if (spacings.size() < 4) return false;
  *pitch = upper_median(spacings);
  *width = upper_median(widths);
  return *pitch > 0 && *width > 0;
}

/// Min (or max) envelope of `f` over boxes of `box` px, smoothed, at full resolution. Computed on
/// a block-pooled copy for speed.
cv::Mat envelope(const cv::Mat& f, int box, bool maximum) {
  const int factor = std::max(1, box / 8);
  const int w = (f.cols + factor - 1) / factor, h = (f.rows + factor - 1) / factor;
  cv::Mat pooled(h, w, CV_32F);
  for (int by = 0; by < h; ++by) {
    for (int bx = 0; bx < w; ++bx) {
      float v = maximum ? -std::numeric_limits<float>::max() : std::numeric_limits<float>::max();
      for (int y = by * factor; y < std::min(f.rows, (by + 1) * factor); ++y) {
        const float* row = f.ptr<float>(y);
        for (int x = bx * factor; x < std::min(f.cols, (bx + 1) * factor); ++x) {
          v = maximum ? std::max(v, row[x]) : std::min(v, row[x]);
        }
      }
      pooled.at<float>(by, bx) = v;
    }
  }
  const int k = std::max(3, (box / factor) | 1);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
  cv::Mat env;
  if (maximum) {
    cv::dilate(pooled, env, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  } else {
    cv::erode(pooled, env, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  }
  cv::blur(env, env, cv::Size(k, k), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  cv::Mat full;
  cv::resize(env, full, f.size(), 0, 0, cv::INTER_LINEAR);
  return full;
}

/// Gaussian and its second derivative (zero sum), radius ceil(3.5 sigma).
void ridge_kernels(double sigma, cv::Mat* g, cv::Mat* d2) {
  const int r = std::max(2, static_cast<int>(std::ceil(3.5 * sigma)));
  *g = cv::Mat(2 * r + 1, 1, CV_32F);
  *d2 = cv::Mat(2 * r + 1, 1, CV_32F);
  double sum = 0;
  std::vector<double> gv(static_cast<std::size_t>(2 * r + 1)), dv(gv.size());
  for (int i = -r; i <= r; ++i) {
    const double t = i;
    const double e = std::exp(-0.5 * t * t / (sigma * sigma));
    gv[static_cast<std::size_t>(i + r)] = e;
    dv[static_cast<std::size_t>(i + r)] = (t * t / (sigma * sigma) - 1.0) / (sigma * sigma) * e;
    sum += e;
  }
  double dmean = 0;
  for (double v : dv) dmean += v / sum;
  dmean /= static_cast<double>(dv.size());
  for (std::size_t i = 0; i < gv.size(); ++i) {
    g->at<float>(static_cast<int>(i)) = static_cast<float>(gv[i] / sum);
    d2->at<float>(static_cast<int>(i)) = static_cast<float>(dv[i] / sum - dmean);
  }
}

/// -d2 response to a unit-height bar of full width `width` at its centre (what a line gives).
double bar_response(const cv::Mat& d2, double width) {
  const int r = d2.rows / 2;
  double resp = 0;
  for (int i = -r; i <= r; ++i) {
    const double cover = std::clamp(0.5 * width + 0.5 - std::abs(static_cast<double>(i)), 0.0, 1.0);
    resp -= d2.at<float>(i + r) * cover;
  }
  return resp;
}

/// Sub-pixel centre across the line: the zero of the first derivative of the Gaussian-smoothed
/// (scale sigma) profile prof(., x), evaluated as a continuous sum of shifted Gaussians over the
/// samples (so there is no pixel locking), by Newton's method from the integer maximum y0.
/// Returns false if it leaves [y0 - 1, y0 + 1].
bool profile_centre(const cv::Mat& prof, int x, int y0, double sigma, double* centre) {
  const int r = static_cast<int>(std::ceil(4.0 * sigma)) + 1;
  const int lo = std::max(0, y0 - r), hi = std::min(prof.rows - 1, y0 + r);
  const double inv_s2 = 1.0 / (sigma * sigma);
  double y = y0;
  for (int it = 0; it < 8; ++it) {
    double d1 = 0, d2 = 0;
    for (int i = lo; i <= hi; ++i) {
      const double t = y - i;
      const double g = std::exp(-0.5 * t * t * inv_s2) * prof.at<float>(i, x);
      d1 += -t * inv_s2 * g;
      d2 += (t * t * inv_s2 - 1.0) * inv_s2 * g;
    }
    if (!(d2 < 0)) return false;  // not a maximum
    const double step = -d1 / d2;
    y += std::clamp(step, -0.5, 0.5);
    if (std::abs(y - y0) > 1.0) return false;
    if (std::abs(step) < 1e-6) break;
  }
  *centre = y;
  return true;
}

/// Ridge maxima of `resp` (lines running along x) down every sampled column, skipping points in
/// `excluded`; sub-pixel centres from the along-line smoothed profile `prof`.
std::vector<std::vector<Candidate>> scan_columns(const cv::Mat& resp, const cv::Mat& prof,
                                                 const cv::Mat& excluded, double tau, int margin,
                                                 double step, double sigma) {
  std::vector<std::vector<Candidate>> columns;
  for (double xs = margin; xs <= resp.cols - 1 - margin; xs += step) {
    const int x = static_cast<int>(std::lround(xs));
    std::vector<Candidate> col;
    for (int y = margin; y <= resp.rows - 1 - margin; ++y) {
      const float v0 = resp.at<float>(y, x);
      if (v0 < tau || excluded.at<unsigned char>(y, x)) continue;
      const float vm = resp.at<float>(y - 1, x), vp = resp.at<float>(y + 1, x);
      if (!(v0 > vm && v0 >= vp)) continue;
      double centre = 0;
      if (!profile_centre(prof, x, y, sigma, &centre)) continue;
      col.push_back({static_cast<double>(x), centre, v0});
    }
    columns.push_back(std::move(col));
  }
  return columns;
}

/// Position of a chain predicted at running coordinate s (linear from its last ~half pitch).
double predict(const Chain& c, double s, double pitch) {
  const Candidate& l = c.back();
  if (c.size() < 2) return l.a;
  std::size_t f = c.size() - 2;
  while (f > 0 && c[f - 1].s >= l.s - 0.5 * pitch) --f;
  const Candidate& e = c[f];
  const double slope = l.s > e.s ? (l.a - e.a) / (l.s - e.s) : 0.0;
  return l.a + slope * (s - l.s);
}

/// Chains the candidates of consecutive columns: each candidate continues the chain whose
/// prediction is nearest (within tol, one candidate per chain), chains idle for more than
/// max_gap px are closed.
std::vector<Chain> trace(const std::vector<std::vector<Candidate>>& columns, double pitch,
                         double tol, double max_gap) {
  std::vector<Chain> done, active;
  for (const auto& col : columns) {
    if (col.empty()) continue;
    const double s = col.front().s;
    std::vector<Chain> still;
    for (auto& c : active) {
      if (s - c.back().s > max_gap) {
        done.push_back(std::move(c));
      } else {
        still.push_back(std::move(c));
      }
    }
    active.swap(still);
    struct Pair {
      double d;
      std::size_t chain, cand;
    };
    std::vector<Pair> pairs;
    for (std::size_t ci = 0; ci < active.size(); ++ci) {
      const double pred = predict(active[ci], s, pitch);
      for (std::size_t k = 0; k < col.size(); ++k) {
        const double d = std::abs(col[k].a - pred);
        if (d < tol) pairs.push_back({d, ci, k});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    std::vector<bool> chain_used(active.size(), false), cand_used(col.size(), false);
    for (const Pair& p : pairs) {
      if (chain_used[p.chain] || cand_used[p.cand]) continue;
      chain_used[p.chain] = cand_used[p.cand] = true;
      active[p.chain].push_back(col[p.cand]);
    }
    for (std::size_t k = 0; k < col.size(); ++k) {
      if (!cand_used[k]) active.push_back(Chain{col[k]});
    }
  }
  for (auto& c : active) done.push_back(std::move(c));
  return done;
}

std::vector<cv::Point2d> chain_points(const Chain& c) {
  std::vector<cv::Point2d> pts;
  pts.reserve(c.size());
  for (const auto& q : c) pts.emplace_back(q.s, q.a);
  return pts;
}

/// Merges chains of the same line broken by gaps longer than the tracing bridges: B continues A
/// when it starts after A ends (within max_join px) and each chain's quadratic extrapolation
/// meets the other's end within tol.
void merge_chains(std::vector<Chain>* chains, double tol, double max_join) {
  bool merged = true;
  while (merged) {
    merged = false;
    std::sort(chains->begin(), chains->end(),
              [](const Chain& a, const Chain& b) { return a.front().s < b.front().s; });
    std::vector<LinePoly> polys;
    for (const auto& c : *chains) {
      if (c.size() >= 2) {
        polys.push_back(fit_line_poly(chain_points(c), true, c.size() >= 6 ? 2 : 1));
      } else {
        LinePoly p;
        p.s_mid = p.s_min = p.s_max = c.front().s;
        p.coef = {c.front().a};
        polys.push_back(p);
      }
    }
    for (std::size_t i = 0; i < chains->size() && !merged; ++i) {
      const Candidate& ea = (*chains)[i].back();
      double best = tol;
      std::size_t best_j = 0;
      for (std::size_t j = 0; j < chains->size(); ++j) {
        if (j == i) continue;
        const Candidate& sb = (*chains)[j].front();
        if (sb.s <= ea.s || sb.s - ea.s > max_join) continue;
        const double e =
            std::max(std::abs(polys[i].at(sb.s) - sb.a), std::abs(polys[j].at(ea.s) - ea.a));
        if (e < best) {
          best = e;
          best_j = j;
        }
      }
      if (best < tol) {
        Chain& a = (*chains)[i];
        Chain& b = (*chains)[best_j];
        a.insert(a.end(), b.begin(), b.end());
        chains->erase(chains->begin() + static_cast<std::ptrdiff_t>(best_j));
        merged = true;
      }
    }
  }
}

/// Removes points farther than residual_px from the line's polynomial (worst group first);
/// returns how many were removed.
int prune_line(std::vector<cv::Point2d>* pts, bool horizontal, int degree, double residual_px) {
  int removed = 0;
  for (int round = 0; round < 50 && pts->size() > 3; ++round) {
    const LinePoly p = fit_line_poly(*pts, horizontal, degree);
    double worst = 0;
    std::vector<double> r(pts->size());
    for (std::size_t i = 0; i < pts->size(); ++i) {
      const cv::Point2d& q = (*pts)[i];
      r[i] = std::abs((horizontal ? q.y : q.x) - p.at(horizontal ? q.x : q.y));
      worst = std::max(worst, r[i]);
    }
    if (worst <= residual_px) break;
    const double limit = std::max(residual_px, 0.7 * worst);
    std::vector<cv::Point2d> kept;
    for (std::size_t i = 0; i < pts->size(); ++i) {
      if (r[i] <= limit) kept.push_back((*pts)[i]);
    }
    removed += static_cast<int>(pts->size() - kept.size());
    pts->swap(kept);
  }
  return removed;
}

/// Lines of one family from the response images oriented so the family runs along x.
/// Returns the lines in image coordinates (swapped back when !horizontal).
struct FamilyResult {
  std::vector<GridLine> lines;
  std::vector<LinePoly> polys;
  int candidates = 0, chains = 0, dropped = 0, outliers = 0;
};

FamilyResult extract_family(const cv::Mat& resp, const cv::Mat& prof, const cv::Mat& other,
                            bool horizontal, double tau, double tau_other, int margin,
                            int exclusion, int fill, double pitch, const LineExtractOptions& o,
                            double s_ref, double step, double sigma) {
  FamilyResult out;
  // The other family's lines, grown along them by `fill` (their response vanishes inside a
  // saturated crossing, which would leave a hole exactly where it matters) and across them by
  // `exclusion`.
  cv::Mat excluded = other > tau_other;
  const cv::Mat grow =
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * exclusion + 1, 2 * fill + 1));
  cv::dilate(excluded, excluded, grow);
  const auto columns = scan_columns(resp, prof, excluded, tau, margin, step, sigma);
  for (const auto& c : columns) out.candidates += static_cast<int>(c.size());
  const double tol = std::max(2.0, 0.2 * pitch);
  std::vector<Chain> chains = trace(columns, pitch, tol, o.max_gap * pitch);
  merge_chains(&chains, tol, 4.0 * pitch);
  out.chains = static_cast<int>(chains.size());

  double longest = 0;
  for (const auto& c : chains) longest = std::max(longest, c.back().s - c.front().s);
  struct Kept {
    double position;
    std::vector<cv::Point2d> pts;
    LinePoly poly;
  };
  std::vector<Kept> kept;
  for (const auto& c : chains) {
    const double extent = c.back().s - c.front().s;
    if (extent < o.accepted_ratio * longest || static_cast<int>(c.size()) < o.min_points) {
      ++out.dropped;
      continue;
    }
    std::vector<cv::Point2d> pts = chain_points(c);
    out.outliers += prune_line(&pts, true, o.poly_degree, o.residual_px);
    if (static_cast<int>(pts.size()) < o.min_points) {
      ++out.dropped;
      continue;
    }
    LinePoly p = fit_line_poly(pts, true, o.poly_degree);
    kept.push_back({p.at(s_ref), std::move(pts), std::move(p)});
  }
  std::sort(kept.begin(), kept.end(),
            [](const Kept& a, const Kept& b) { return a.position < b.position; });
  std::vector<double> positions;
  for (const auto& k : kept) positions.push_back(k.position);
  const std::vector<int> index = index_lines(positions);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    GridLine line;
    line.index = index[i];
    line.points = std::move(kept[i].pts);
    LinePoly p = std::move(kept[i].poly);
    if (!horizontal) {
      for (auto& q : line.points) std::swap(q.x, q.y);
      p.horizontal = false;
    }
    out.lines.push_back(std::move(line));
    out.polys.push_back(std::move(p));
  }
  return out;
}

}  // namespace

LineExtraction extract_lines(const cv::Mat& image, const LineExtractOptions& o) {
  if (image.empty()) throw Error("line extraction: empty image", Error::kInput);
  if (image.cols < 16 || image.rows < 16)
    throw Error("line extraction: image " + std::to_string(image.cols) + "x" +
                    std::to_string(image.rows) + " is too small",
                Error::kInput);
  LineExtraction out;
  out.width_px = image.cols;
  out.height_px = image.rows;
  cv::Mat gray = to_gray_float(image);

  // 1. Polarity and global normalization: lines bright, background 0, line level 1.
  const std::vector<double> pc = percentiles(gray, {0.005, 0.01, 0.5, 0.99, 0.995});
  out.polarity = o.polarity;
  if (out.polarity == LinePolarity::kAuto) {
    out.polarity = (pc[3] - pc[2]) > (pc[2] - pc[1]) ? LinePolarity::kBright : LinePolarity::kDark;
  }
  const bool dark = out.polarity == LinePolarity::kDark;
  if (dark) gray = -gray;
  const double bg0 = dark ? -pc[2] : pc[2];
  const double top0 = dark ? -pc[0] : pc[4];
  const double contrast0 = top0 - bg0;
  if (!(contrast0 > 0)) {
    throw Error("line extraction: the " + std::to_string(image.cols) + "x" +
                    std::to_string(image.rows) + " image has no contrast (median " +
                    std::to_string(pc[2]) + ", " + line_polarity_name(out.polarity) +
                    " lines expected)",
                Error::kInput);
  }
  cv::Mat n0 = (gray - bg0) / contrast0;

  // 2. Pitch and width of each family.
  double pitch_h = o.pitch_px, pitch_v = o.pitch_px, width_h = o.width_px, width_v = o.width_px;
  int profiles_h = 0, profiles_v = 0;
  double ph = 0, pv = 0, wh = 0, wv = 0;
  const bool ok_h = measure_runs(n0, true, &ph, &wh, &profiles_h);
  const bool ok_v = measure_runs(n0, false, &pv, &wv, &profiles_v);
  if (o.pitch_px <= 0 || o.width_px <= 0) {
    if (!ok_h && !ok_v) {
      std::ostringstream s;
      s << "line extraction: no periodic line pattern found in the " << image.cols << "x"
        << image.rows << " image (" << line_polarity_name(out.polarity)
        << " lines; looked for runs of line pixels down " << profiles_h
        << " central columns and along " << profiles_v
        << " central rows, fewer than 5 lines each); pass --pitch and --width, or --polarity";
      throw Error(s.str(), Error::kInput);
    }
    if (!ok_h) {
      ph = pv;
      wh = wv;
    }
    if (!ok_v) {
      pv = ph;
      wv = wh;
    }
    if (o.pitch_px <= 0) {
      pitch_h = ph;
      pitch_v = pv;
    }
    if (o.width_px <= 0) {
      width_h = wh;
      width_v = wv;
    }
  }
  out.pitch_horizontal = pitch_h;
  out.pitch_vertical = pitch_v;
  out.width = 0.5 * (width_h + width_v);
  out.sigma = o.sigma_px > 0 ? o.sigma_px : std::max(1.0, 0.4 * out.width);
  const double pitch = std::max(pitch_h, pitch_v);
  out.step = o.step_px > 0 ? o.step_px : std::max(1.0, std::min(pitch_h, pitch_v) / 16.0);

  // 3. Local normalization.
  const int box = std::max(3, static_cast<int>(std::lround(1.25 * pitch)) | 1);
  const cv::Mat bg = envelope(gray, box, false);
  const cv::Mat top = envelope(gray, box, true);
  cv::Mat range = cv::max(top - bg, 0.25 * contrast0);
  cv::Mat n = (gray - bg) / range;

  // 4. Ridge filters.
  cv::Mat g, d2;
  ridge_kernels(out.sigma, &g, &d2);
  cv::Mat resp_h, resp_v;
  cv::sepFilter2D(n, resp_h, CV_32F, g, d2, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  cv::sepFilter2D(n, resp_v, CV_32F, d2, g, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  resp_h = -resp_h;
  resp_v = -resp_v;
  const double tau = o.threshold * bar_response(d2, out.width);
  out.along_sigma = o.along_sigma_px > 0 ? o.along_sigma_px : 2.0 * out.sigma;
  const int margin = static_cast<int>(std::ceil(3.5 * std::max(out.sigma, out.along_sigma))) + 2;
  const int exclusion =
      static_cast<int>(std::ceil(o.crossing_margin * std::max(out.sigma, out.along_sigma)));
  const int fill = static_cast<int>(std::ceil(0.5 * out.width + 2.0 * out.sigma));

  // Along-line smoothed intensity, for the sub-pixel centres.
  cv::Mat ga, unused;
  ridge_kernels(out.along_sigma, &ga, &unused);
  const cv::Mat delta = (cv::Mat_<float>(1, 1) << 1.0f);
  cv::Mat prof_h, prof_v;
  cv::sepFilter2D(n, prof_h, CV_32F, ga, delta, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  cv::sepFilter2D(n, prof_v, CV_32F, delta, ga, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);

  // 5-7. Each family, with the vertical one transposed so it runs along x.
  FamilyResult fh = extract_family(resp_h, prof_h, resp_v, true, tau, tau, margin, exclusion, fill,
                                   pitch_h, o, 0.5 * (image.cols - 1), out.step, out.sigma);
  cv::Mat rv_t, rh_t, pv_t;
  cv::transpose(resp_v, rv_t);
  cv::transpose(resp_h, rh_t);
  cv::transpose(prof_v, pv_t);
  FamilyResult fv = extract_family(rv_t, pv_t, rh_t, false, tau, tau, margin, exclusion, fill,
                                   pitch_v, o, 0.5 * (image.rows - 1), out.step, out.sigma);
  out.candidates_horizontal = fh.candidates;
  out.candidates_vertical = fv.candidates;
  out.chains_horizontal = fh.chains;
  out.chains_vertical = fv.chains;
  out.dropped_short = fh.dropped + fv.dropped;
  out.outliers_removed = fh.outliers + fv.outliers;
  out.lines.horizontal = std::move(fh.lines);
  out.lines.vertical = std::move(fv.lines);
  out.horizontal_polys = std::move(fh.polys);
  out.vertical_polys = std::move(fv.polys);
  out.lines.pitch = 0.5 * (pitch_h + pitch_v);
  std::vector<double> sh, sv;
  for (const auto& p : out.horizontal_polys) sh.push_back(p.slope(0.5 * (image.cols - 1)));
  for (const auto& p : out.vertical_polys) sv.push_back(p.slope(0.5 * (image.rows - 1)));
  out.lines.hor_slope = upper_median(sh);
  out.lines.ver_slope = upper_median(sv);
  return out;
}

}  // namespace ldc

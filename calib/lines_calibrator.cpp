// SPDX-License-Identifier: Apache-2.0
// Single line-grid image -> radial lens model (S.-B. Cho's template of straight, parallel,
// perpendicular lines): the driver (extraction, initial guess, refinement, outlier passes) and
// its report.
#include "calib/lines_calibrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>

#include "calib/radial_center.h"
#include "calib/radial_fit.h"
#include "host/util/error.h"
#include "host/util/image_io.h"
#include "host/util/stats.h"
#include "host/util/timing.h"

namespace ldc {
namespace {

using Clock = SteadyClock;

constexpr double kInf = std::numeric_limits<double>::infinity();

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
  return calibrate_lines(read_gray_image(path), options, path);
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

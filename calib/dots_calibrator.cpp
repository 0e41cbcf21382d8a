// SPDX-License-Identifier: Apache-2.0
// Single dot-pattern image -> radial lens model (Vo et al., Optics Express 23, 2015): the driver.
#include "calib/dots_calibrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "host/util/error.h"
#include "host/util/image_io.h"
#include "host/util/stats.h"
#include "host/util/timing.h"

namespace ldc {
namespace {

using Clock = SteadyClock;

const char* polarity_text(DotPolarity p) {
  switch (p) {
    case DotPolarity::kDark:
      return "dark";
    case DotPolarity::kBright:
      return "bright";
    case DotPolarity::kAuto:
      break;
  }
  return "auto";
}

// Removes the dots whose corrected residual is an outlier of its family; returns how many.
int remove_outliers(std::vector<GridLine>* lines, bool horizontal, const VoRadialModel& model,
                    const DotsCalibrationOptions& opt) {
  const auto res = corrected_line_residuals(*lines, horizontal, model);
  std::vector<double> all;
  for (const auto& r : res) {
    for (double v : r) {
      if (std::isfinite(v)) all.push_back(v);
    }
  }
  // |residual| of a normal error: median = 0.6745 sigma.
  const double sigma = kMadToSigma * upper_median(all);
  const double limit = std::max(opt.outlier_sigma * sigma, opt.outlier_min_px);
  int removed = 0;
  std::vector<GridLine> kept;
  for (std::size_t l = 0; l < lines->size(); ++l) {
    GridLine& line = (*lines)[l];
    std::vector<cv::Point2d> pts;
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      const double r = res[l][i];
      if (std::isfinite(r) && r <= limit) {
        pts.push_back(line.points[i]);
      } else {
        ++removed;
      }
    }
    line.points.swap(pts);
    if (line.points.size() >= 3) {
      kept.push_back(std::move(line));
    } else {
      removed += static_cast<int>(line.points.size());
    }
  }
  lines->swap(kept);
  return removed;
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

}  // namespace

nlohmann::json residual_summary_json(const Residuals& residuals) {
  return residuals_json(residuals, false);
}

nlohmann::json dots_options_json(const DotsCalibrationOptions& o) {
  return {
      {"detect",
       {{"polarity", polarity_text(o.detect.polarity)},
        {"background_sigma", o.detect.background_sigma},
        {"valid_background_fraction", o.detect.valid_background_fraction},
        {"max_shading", o.detect.max_shading},
        {"threshold", o.detect.threshold},
        {"size_ratio", o.detect.size_ratio},
        {"axis_ratio", o.detect.axis_ratio},
        {"pitch_ratio", o.detect.pitch_ratio},
        {"min_area", o.detect.min_area}}},
      {"grouping",
       {{"search_ratio", o.grouping.search_ratio},
        {"max_missing", o.grouping.max_missing},
        {"accepted_ratio", o.grouping.accepted_ratio},
        {"residual_px", o.grouping.residual_px}}},
      {"fit",
       {{"num_coef", o.fit.num_coef},
        {"num_forward_coef", o.fit.num_forward_coef > 0 ? o.fit.num_forward_coef : o.fit.num_coef},
        {"perspective", o.fit.perspective},
        {"refine_iterations", o.fit.refine_iterations}}},
      {"fine_center", o.fine_center},
      {"discorpy_center", o.discorpy_center},
      {"center", o.center ? nlohmann::json{o.center->x, o.center->y} : nlohmann::json()},
      {"fine", {{"radius", o.fine.radius}, {"step", o.fine.step}, {"min_step", o.fine.min_step}}},
      {"outlier_sigma", o.outlier_sigma},
      {"outlier_min_px", o.outlier_min_px},
      {"outlier_passes", o.outlier_passes},
  };
}

DotsCalibration calibrate_dots(const cv::Mat& image, const DotsCalibrationOptions& options,
                               const std::string& source) {
  const std::string name = source.empty() ? std::string("dot pattern") : source;
  if (image.empty()) throw Error(name + ": empty image", Error::kInput);
  const auto t_start = Clock::now();
  DotsCalibration out;
  out.source = source;

  out.detection = detect_dots(image, options.detect);
  out.timing.detect = ms_since(t_start);
  const auto n_dots = static_cast<int>(out.detection.dots.size());
  if (n_dots < options.min_dots) {
    std::ostringstream s;
    s << name << ": found " << n_dots << " dots, need at least " << options.min_dots << " ("
      << out.detection.describe() << ")";
    throw Error(s.str(), Error::kInput);
  }

  auto t = Clock::now();
  out.lines = group_lines(dot_points(out.detection), out.detection.pitch, options.grouping);
  out.timing.group = ms_since(t);
  const auto nh = static_cast<int>(out.lines.horizontal.size());
  const auto nv = static_cast<int>(out.lines.vertical.size());
  if (nh < options.min_lines || nv < options.min_lines) {
    std::ostringstream s;
    s << name << ": grouped " << nh << " horizontal and " << nv << " vertical lines from " << n_dots
      << " dots, need at least " << options.min_lines << " of each (pitch " << out.lines.pitch
      << " px, slopes " << out.lines.hor_slope << " / " << out.lines.ver_slope << ", search ratio "
      << options.grouping.search_ratio << ", accepted ratio " << options.grouping.accepted_ratio
      << "; " << out.detection.describe() << ")";
    throw Error(s.str(), Error::kInput);
  }

  const int w = image.cols, h = image.rows;
  cv::Point2d center;
  double max_radius = 0;
  for (int pass = 0;; ++pass) {
    t = Clock::now();
    out.coarse_center = options.center            ? *options.center
                        : options.discorpy_center ? find_center_coarse_midpoint(out.lines)
                                                  : find_center_coarse(out.lines);
    center = options.fine_center && !options.center
                 ? find_center_fine(out.lines, out.coarse_center,
                                    max_corner_radius(out.coarse_center, w, h), options.fit,
                                    options.fine)
                 : out.coarse_center;
    out.timing.center += ms_since(t);
    if (!(center.x >= 0 && center.x <= w - 1 && center.y >= 0 && center.y <= h - 1)) {
      std::ostringstream s;
      s << name << ": the centre of distortion (" << center.x << ", " << center.y
        << ") is outside the " << w << "x" << h
        << " image: the lines show no consistent radial distortion";
      throw Error(s.str(), Error::kModel);
    }
    max_radius = max_corner_radius(center, w, h);
    t = Clock::now();
    out.fit = fit_radial(out.lines, center, max_radius, options.fit);
    out.timing.fit += ms_since(t);
    if (options.outlier_sigma <= 0 || pass >= options.outlier_passes) break;
    const int removed = remove_outliers(&out.lines.horizontal, true, out.fit.model, options) +
                        remove_outliers(&out.lines.vertical, false, out.fit.model, options);
    out.outliers_removed += removed;
    if (removed == 0) break;
  }

  out.monotonic = check_radial_monotonic(out.fit.model.backward, max_radius);
  if (!out.monotonic.ok) {
    std::ostringstream s;
    s << name << ": the fitted radial model folds over at distorted radius "
      << out.monotonic.largest_valid_radius << " px, but the image reaches " << max_radius
      << " px from the centre (" << center.x << ", " << center.y
      << "); try another --num-coef, or a target that reaches the corners";
    throw Error(s.str(), Error::kModel);
  }
  out.before = straightness_residuals(out.lines, center);
  out.after = straightness_residuals(undistort_lines(out.lines, out.fit.model), center);
  out.timing.total = ms_since(t_start);

  LensModel& lens = out.lens;
  lens.kind = LensKind::kRadial;
  lens.direction = MapDirection::kUndistortedToDistorted;
  lens.image_width = w;
  lens.image_height = h;
  lens.xcenter = center.x;
  lens.ycenter = center.y;
  lens.radial = out.fit.model.backward;
  lens.provenance = {
      {"calibrator", "ldc calibrate dots"},
      {"method", "single dot-pattern image, Vo et al., Optics Express 23 (2015)"},
      {"source", source},
      {"settings", dots_options_json(options)},
      {"dots", n_dots},
      {"lines",
       {{"horizontal", out.lines.horizontal.size()}, {"vertical", out.lines.vertical.size()}}},
      {"outliers_removed", out.outliers_removed},
      {"center_coarse", {out.coarse_center.x, out.coarse_center.y}},
      {"forward", out.fit.model.forward},
      {"forward_max_error_px", out.fit.forward_max_error},
      {"residuals_px",
       {{"before", residual_summary_json(out.before)},
        {"after", residual_summary_json(out.after)}}},
  };
  return out;
}

DotsCalibration calibrate_dots_file(const std::string& path,
                                    const DotsCalibrationOptions& options) {
  check_image_file(path);
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot read the image (" + e.what() + ")", Error::kInput);
  }
  if (image.empty())
    throw Error(path + ": cannot read the image (missing or not an image)", Error::kInput);
  return calibrate_dots(image, options, path);
}

nlohmann::json dots_report(const DotsCalibration& c, const DotsCalibrationOptions& options) {
  const DotDetection& d = c.detection;
  return {
      {"format", "ldc-dots-report"},
      {"version", kDotsReportVersion},
      {"source", c.source},
      {"image", {{"width", c.lens.image_width}, {"height", c.lens.image_height}}},
      {"settings", dots_options_json(options)},
      {"detection",
       {{"dots", d.dots.size()},
        {"components", d.components},
        {"rejected",
         {{"border_or_shaded", d.rejected_border},
          {"size", d.rejected_size},
          {"shape", d.rejected_shape},
          {"misplaced", d.rejected_misplaced}}},
        {"polarity", polarity_text(d.polarity)},
        {"threshold", d.threshold},
        {"threshold_from_otsu", d.otsu},
        {"background",
         {{"sigma_px", d.background.sigma},
          {"closing_px", d.background.closing * d.background.factor},
          {"reduction", d.background.factor}}},
        {"searched_fraction", d.valid_fraction},
        {"median_area_px", d.median_area},
        {"pitch_px", d.pitch}}},
      {"grouping",
       {{"hor_slope", c.lines.hor_slope},
        {"ver_slope", c.lines.ver_slope},
        {"horizontal_lines", c.lines.horizontal.size()},
        {"vertical_lines", c.lines.vertical.size()},
        {"outliers_removed", c.outliers_removed}}},
      {"center",
       {{"coarse", {c.coarse_center.x, c.coarse_center.y}},
        {"final", {c.lens.xcenter, c.lens.ycenter}},
        {"method", options.center            ? "given"
                   : options.fine_center     ? "fine"
                   : options.discorpy_center ? "coarse-midpoint (discorpy)"
                                             : "coarse"}}},
      {"backward", c.fit.model.backward},
      {"forward", c.fit.model.forward},
      {"forward_max_error_px", c.fit.forward_max_error},
      {"least_squares_rows", c.fit.equations},
      {"monotonic", {{"ok", c.monotonic.ok}, {"max_radius_px", c.monotonic.max_radius}}},
      {"residuals_px",
       {{"before", residuals_json(c.before, true)}, {"after", residuals_json(c.after, true)}}},
      {"timing_ms",
       {{"detect", c.timing.detect},
        {"group", c.timing.group},
        {"center", c.timing.center},
        {"fit", c.timing.fit},
        {"total", c.timing.total}}},
  };
}

}  // namespace ldc

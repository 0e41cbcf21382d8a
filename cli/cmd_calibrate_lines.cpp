// SPDX-License-Identifier: Apache-2.0
// `ldc calibrate lines`: one line-grid image -> radial lens file (S.-B. Cho's line template
// method).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "calib/lines_calibrator.h"
#include "calib/residual_plot.h"
#include "cli/commands.h"
#include "host/lens/lens_io.h"
#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace cli {
namespace {

struct LinesArgs {
  std::string image, out, report, plot, plot_before;
  std::string polarity = "auto";
  std::string objective = "straight";
  bool fix_center = false;
  LinesCalibrationOptions opt;
};

void print_residuals(const char* label, const Residuals& r) {
  std::printf("%s %s\n", label, describe_residuals(r, "points", 4).c_str());
}

void run(LinesArgs& a) {
  a.opt.extract.polarity = line_polarity_from_name(a.polarity);
  a.opt.fit.objective = parse_lines_objective(a.objective);
  a.opt.fit.fit_center = !a.fix_center;
  if (a.fix_center && !a.opt.center) throw Error("--fix-center needs --center X,Y", Error::kUsage);
  const LinesCalibration c = calibrate_lines_file(a.image, a.opt);

  std::printf("%s: %s\n", a.image.c_str(), c.extraction.describe().c_str());
  std::printf("centre of distortion (%.3f, %.3f) px%s; started at (%.3f, %.3f) (%s centre)\n",
              c.model.center.x, c.model.center.y, a.fix_center ? " (fixed)" : "", c.start_center.x,
              c.start_center.y, c.start_center_source.c_str());
  std::printf(
      "r_d = r_u (1 + k1 r_u^2 + k2 r_u^4): k1 = %.9g, k2 = %.9g (initial guess from tangent "
      "slopes: %.6g, %.6g)\n",
      c.model.k1, c.model.k2, c.guess.model.k1, c.guess.model.k2);
  std::printf(
      "refined on the %s objective: %d evaluations in %d Nelder-Mead runs, %d outlier points "
      "removed\n",
      a.objective == "straight" ? "straight-line" : "parallel/perpendicular", c.fit.evaluations,
      c.fit.runs, c.outliers_removed);
  print_residuals("residual before:", c.before);
  print_residuals("residual after: ", c.after);
  std::printf(
      "objectives at the result: straight-line RMS %.4f px; parallel/perpendicular E %.3g (E1 "
      "%.3g, E2 %.3g, %zu base points)\n",
      c.straightness_rms, c.parallel.e, c.parallel.e1, c.parallel.e2, c.base_points.size());
  std::printf("time %.3f s (extract %.3f, guess %.3f, fit %.3f)\n", c.timing.total / 1000.0,
              c.timing.extract / 1000.0, c.timing.guess / 1000.0, c.timing.fit / 1000.0);

  save_lens_json(c.lens, a.out);
  std::cout << "wrote " << a.out << "\n";
  if (!a.report.empty()) {
    atomic_write_text(a.report, lines_report(c, a.opt).dump(2) + "\n");
    std::cout << "wrote " << a.report << "\n";
  }
  if (!a.plot.empty()) {
    write_residual_plot(c.after, "Residuals after correction: " + a.image, a.plot);
    std::cout << "wrote " << a.plot << "\n";
  }
  if (!a.plot_before.empty()) {
    write_residual_plot(c.before, "Residuals before correction: " + a.image, a.plot_before);
    std::cout << "wrote " << a.plot_before << "\n";
  }
}

}  // namespace

void add_calibrate_lines_command(CLI::App& calibrate) {
  auto a = std::make_shared<LinesArgs>();
  LinesCalibrationOptions& o = a->opt;
  CLI::App* cmd = calibrate.add_subcommand("lines",
                                           "Calibrate a radial model r_d = r_u (1 + k1 r_u^2 + k2 "
                                           "r_u^4) from one image of a line grid (S.-B. Cho)");
  cmd->add_option("--image", a->image,
                  "Line-grid image (dark or bright thin lines, near-horizontal and near-vertical)")
      ->required();
  cmd->add_option("--out", a->out, "Lens file to write (ldc JSON, kind radial {1, 0, k1, 0, k2})")
      ->required()
      ->check(output_file());
  cmd->add_option("--report", a->report,
                  "JSON report: extraction, lines, guess, fit, residuals per line and per point")
      ->check(output_file());
  cmd->add_option("--plot", a->plot, "PNG: residual vs radius after correction")
      ->check(output_image());
  cmd->add_option("--plot-before", a->plot_before, "PNG: residual vs radius before correction")
      ->check(output_image());
  cmd->add_option("--objective", a->objective,
                  "straight (sum of squared distances from best-fit lines) | parallel (Cho's E = "
                  "(E1 + E2) / 2)")
      ->check(CLI::IsMember(enum_names(kLinesObjectiveNames)))
      ->capture_default_str();
  cmd->add_option_function<std::vector<double>>(
         "--center", [a](const std::vector<double>& v) { a->opt.center = cv::Point2d(v[0], v[1]); },
         "Initial centre of distortion X,Y (px); default: Vo's coarse centre, else the image "
         "centre")
      ->expected(2)
      ->delimiter(',');
  cmd->add_flag("--fix-center", a->fix_center,
                "Keep the centre given by --center (refine k1, k2 only)");
  cmd->add_option("--polarity", a->polarity, "auto | dark | bright lines")
      ->check(CLI::IsMember(enum_names(kLinePolarityNames)))
      ->capture_default_str();
  cmd->add_option("--pitch", o.extract.pitch_px, "Line spacing, px (0 = measured)")
      ->capture_default_str();
  cmd->add_option("--width", o.extract.width_px, "Line width, px (0 = measured)")
      ->capture_default_str();
  cmd->add_option("--sigma", o.extract.sigma_px, "Ridge-filter scale, px (0 = 0.4 x width)")
      ->capture_default_str();
  cmd->add_option("--along-sigma", o.extract.along_sigma_px,
                  "Smoothing along the lines, px (0 = 2 x sigma)")
      ->capture_default_str();
  cmd->add_option("--step", o.extract.step_px,
                  "Sample spacing along the lines, px (0 = pitch / 16)")
      ->capture_default_str();
  cmd->add_option("--threshold", o.extract.threshold,
                  "Ridge response to accept a point, fraction of a line's")
      ->capture_default_str();
  cmd->add_option("--crossing-margin", o.extract.crossing_margin,
                  "Skip points within width/2 + this many sigmas of a crossing line")
      ->capture_default_str();
  cmd->add_option("--max-gap", o.extract.max_gap, "Tracing bridges gaps up to this many pitches")
      ->capture_default_str();
  cmd->add_option("--accepted-ratio", o.extract.accepted_ratio,
                  "Drop lines shorter than this fraction of the longest")
      ->capture_default_str();
  cmd->add_option("--residual", o.extract.residual_px,
                  "Drop points farther than this from their line's polynomial, px")
      ->capture_default_str();
  cmd->add_option("--base-offset", o.base_offset,
                  "Up/down positions around base points, pitches (parallel objective)")
      ->capture_default_str();
  cmd->add_option("--outlier-sigma", o.outlier_sigma,
                  "Drop corrected points beyond this many robust sigmas (0 = keep all)")
      ->capture_default_str();
  cmd->add_option("--outlier-min", o.outlier_min_px, "... but never below this residual, px")
      ->capture_default_str();
  cmd->add_option("--max-evaluations", o.fit.max_evaluations,
                  "Objective evaluations per Nelder-Mead run")
      ->capture_default_str();
  cmd->add_option("--restarts", o.fit.restarts, "Nelder-Mead restarts from the best point")
      ->capture_default_str();
  cmd->add_option("--min-lines", o.min_lines, "Fewer lines in either family is an error")
      ->capture_default_str();
  cmd->callback([a]() { run(*a); });
}

}  // namespace cli
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// `ldc calibrate dots`: one dot-pattern image -> radial lens file (Vo et al. 2015, as discorpy).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "calib/discorpy_io.h"
#include "calib/dots_calibrator.h"
#include "calib/residual_plot.h"
#include "cli/commands.h"
#include "host/lens/lens_io.h"
#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace cli {
namespace {

struct DotsArgs {
  std::string image, out, report, plot, plot_before, export_discorpy;
  std::string polarity = "auto";
  bool coarse = false, fine = false;  ///< --coarse-center, --fine-center
  DotsCalibrationOptions opt;
};

void print_family(const char* label, const Residuals& r) {
  std::printf("%s %s\n", label, describe_residuals(r, "dots", 3).c_str());
}

void run(DotsArgs& a) {
  a.opt.detect.polarity = dot_polarity_from_name(a.polarity);
  if (a.coarse && a.fine)
    throw Error("--coarse-center and --fine-center exclude each other", Error::kUsage);
  // The fine search is the default; --discorpy-center reproduces discorpy's coarse centre, so it
  // implies --coarse-center unless --fine-center is given too.
  a.opt.fine_center = !(a.coarse || (a.opt.discorpy_center && !a.fine));
  if (a.opt.fit.num_coef < 1 || a.opt.fit.num_coef > 12)
    throw Error("--num-coef must be 1..12", Error::kUsage);
  const DotsCalibration c = calibrate_dots_file(a.image, a.opt);

  std::printf(
      "%s: %dx%d, %zu dots (pitch %.2f px, %s dots), %zu horizontal + %zu vertical lines, %d "
      "outlier dots removed\n",
      a.image.c_str(), c.lens.image_width, c.lens.image_height, c.detection.dots.size(),
      c.detection.pitch, c.detection.polarity == DotPolarity::kBright ? "bright" : "dark",
      c.lines.horizontal.size(), c.lines.vertical.size(), c.outliers_removed);
  std::printf("centre of distortion (%.3f, %.3f) px%s\n", c.lens.xcenter, c.lens.ycenter,
              a.opt.center            ? " (given)"
              : a.opt.fine_center     ? " (fine search)"
              : a.opt.discorpy_center ? " (discorpy's coarse midpoint)"
                                      : " (curvature zero crossing)");
  std::printf("backward r_d/r_u = sum k_i r_u^i:");
  for (std::size_t i = 0; i < c.lens.radial.size(); ++i)
    std::printf(" k%zu=%.9g", i, c.lens.radial[i]);
  std::printf("\n");
  print_family("residual before:", c.before);
  print_family("residual after: ", c.after);
  std::printf("time %.3f s (detect %.3f, group %.3f, centre %.3f, fit %.3f)\n",
              c.timing.total / 1000.0, c.timing.detect / 1000.0, c.timing.group / 1000.0,
              c.timing.center / 1000.0, c.timing.fit / 1000.0);

  const std::string name = std::filesystem::path(a.image).filename().string();
  save_lens_json(c.lens, a.out);
  std::cout << "wrote " << a.out << "\n";
  if (!a.report.empty()) {
    atomic_write_text(a.report, dots_report(c, a.opt).dump(2) + "\n");
    std::cout << "wrote " << a.report << "\n";
  }
  if (!a.plot.empty()) {
    write_residual_plot(c.after, "Residuals after correction: " + name, a.plot);
    std::cout << "wrote " << a.plot << "\n";
  }
  if (!a.plot_before.empty()) {
    write_residual_plot(c.before, "Residuals before correction: " + name, a.plot_before);
    std::cout << "wrote " << a.plot_before << "\n";
  }
  if (!a.export_discorpy.empty()) {
    write_discorpy_coefficients(lens_to_discorpy(c.lens), a.export_discorpy);
    std::cout << "wrote " << a.export_discorpy << "\n";
  }
}

}  // namespace

void add_calibrate_dots_command(CLI::App& calibrate) {
  auto a = std::make_shared<DotsArgs>();
  DotsCalibrationOptions& o = a->opt;
  CLI::App* cmd = calibrate.add_subcommand(
      "dots", "Calibrate a radial (discorpy) model from one dot-pattern image (Vo et al. 2015)");
  cmd->add_option("--image", a->image, "Dot-pattern image")->required();
  cmd->add_option("--out", a->out, "Lens file to write (ldc JSON, kind radial)")
      ->required()
      ->check(output_file());
  cmd->add_option("--report", a->report,
                  "JSON report: detection, lines, coefficients, residuals per line and per dot")
      ->check(output_file());
  cmd->add_option("--plot", a->plot, "PNG: residual vs radius after correction")
      ->check(output_image());
  cmd->add_option("--plot-before", a->plot_before, "PNG: residual vs radius before correction")
      ->check(output_image());
  cmd->add_option("--export-discorpy", a->export_discorpy,
                  "Also write the discorpy coefficient text (xcenter, ycenter, factor0..n)");
  cmd->add_option("--num-coef", o.fit.num_coef, "Backward polynomial coefficients k0..k(n-1)")
      ->capture_default_str();
  cmd->add_option("--num-forward-coef", o.fit.num_forward_coef,
                  "Forward coefficients (0 = --num-coef)")
      ->capture_default_str();
  cmd->add_flag_callback(
      "--perspective", [a]() { a->opt.fit.perspective = true; },
      "Model a slightly tilted target: a pencil of lines with projective spacing (default)");
  cmd->add_flag_callback(
      "--no-perspective", [a]() { a->opt.fit.perspective = false; },
      "Parallel, equally spaced ideal lines, as in Vo et al.");
  cmd->add_option("--refine", o.fit.refine_iterations,
                  "Re-estimations of the ideal lines from the corrected dots (0 = Vo's single fit)")
      ->capture_default_str();
  cmd->add_flag(
      "--discorpy-center", o.discorpy_center,
      "Coarse centre as discorpy's find_cod_coarse (midpoint of the lines around the curvature "
      "sign change) instead of the interpolated zero, and no fine search: reproduces discorpy's "
      "centre");
  cmd->add_flag("--fine-center", a->fine,
                "Refine the centre by a straightness search around the coarse one (the default; "
                "with --discorpy-center: refine discorpy's centre)");
  cmd->add_flag("--coarse-center", a->coarse,
                "The coarse centre only (curvature zero crossing, or discorpy's with "
                "--discorpy-center), no straightness search: faster, less accurate");
  cmd->add_option("--fine-radius", o.fine.radius, "Fine search half-window, px")
      ->capture_default_str();
  cmd->add_option_function<std::vector<double>>(
         "--center", [a](const std::vector<double>& v) { a->opt.center = cv::Point2d(v[0], v[1]); },
         "Known centre of distortion X Y (px): no search")
      ->expected(2)
      ->delimiter(',');
  cmd->add_option("--threshold", o.detect.threshold,
                  "Dot contrast threshold in (0,1) (|1 - image/background|); 0 = Otsu")
      ->capture_default_str();
  cmd->add_option("--polarity", a->polarity, "auto | dark | bright dots")
      ->check(CLI::IsMember(enum_names(kDotPolarityNames)))
      ->capture_default_str();
  cmd->add_option("--background-sigma", o.detect.background_sigma,
                  "Plain low-pass background sigma, px (0 = automatic, pitch scale)")
      ->capture_default_str();
  cmd->add_option("--valid-fraction", o.detect.valid_background_fraction,
                  "Search only where the background exceeds this fraction of its bright level")
      ->capture_default_str();
  cmd->add_option("--max-shading", o.detect.max_shading,
                  "Drop dots whose background varies more than this fraction across a dot")
      ->capture_default_str();
  cmd->add_option("--size-ratio", o.detect.size_ratio,
                  "Dot area within (1 +- r) x the neighbours' median")
      ->capture_default_str();
  cmd->add_option("--axis-ratio", o.detect.axis_ratio,
                  "Dot ellipse axis ratio at most (1 + r) x the neighbours'")
      ->capture_default_str();
  cmd->add_option("--search-ratio", o.grouping.search_ratio,
                  "Line tracing: search radius in pitches")
      ->capture_default_str();
  cmd->add_option("--max-missing", o.grouping.max_missing, "Line tracing: missing dots bridged")
      ->capture_default_str();
  cmd->add_option("--accepted-ratio", o.grouping.accepted_ratio,
                  "Drop lines shorter than this fraction of the longest")
      ->capture_default_str();
  cmd->add_option("--residual", o.grouping.residual_px,
                  "Drop dots farther than this from their line's parabola, px")
      ->capture_default_str();
  cmd->add_option("--outlier-sigma", o.outlier_sigma,
                  "Drop corrected dots beyond this many robust sigmas (0 = keep all)")
      ->capture_default_str();
  cmd->add_option("--outlier-min", o.outlier_min_px, "... but never below this residual, px")
      ->capture_default_str();
  cmd->callback([a]() { run(*a); });
}

}  // namespace cli
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// `ldc calibrate chessboard`: several chessboard views -> Brown, rational or fisheye lens file.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "calib/chessboard_calibrator.h"
#include "cli/commands.h"
#include "host/lens/lens_io.h"
#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace cli {

void add_calibrate_chessboard_command(CLI::App& calibrate);

namespace {
struct ChessboardArgs {
  std::string pattern = "9x6";
  double square = 1;
  std::string model = "brown";
  std::string detector = "auto";
  std::vector<std::string> images;
  std::string images_dir;
  std::string out, report, overlay_dir;
  bool drop_outliers = false, zero_tangent = false, fix_k3 = false;
  double outlier_factor = 2.0;
  int min_views = 3;
};

void run(const ChessboardArgs& a) {
  const cv::Size size = parse_pattern_size(a.pattern);
  if (!(a.square > 0)) throw Error("--square must be > 0", Error::kUsage);
  if (a.images.empty() == a.images_dir.empty())
    throw Error("give the views with exactly one of --images or --images-dir", Error::kUsage);
  const std::vector<std::string> paths =
      a.images_dir.empty() ? a.images : list_image_files(a.images_dir);
  ChessboardOptions opt;
  opt.model = parse_chessboard_model(a.model);
  opt.drop_outliers = a.drop_outliers;
  opt.zero_tangent = a.zero_tangent;
  opt.fix_k3 = a.fix_k3;
  opt.outlier_factor = a.outlier_factor;
  opt.min_views = a.min_views;
  const ChessboardPattern pattern{size.width, size.height, a.square};

  const std::vector<ChessboardView> views =
      detect_chessboard_files(paths, size, parse_chessboard_detector(a.detector));
  const ChessboardCalibration result = calibrate_chessboard(views, pattern, opt);

  std::printf("chessboard %s, square %g, model %s: board found in %zu of %zu images\n",
              a.pattern.c_str(), a.square, a.model.c_str(), result.views.size(), views.size());
  for (const std::string& s : result.not_found)
    std::printf("  %-32s not found\n", std::filesystem::path(s).filename().string().c_str());
  std::size_t outliers = 0;
  for (const ViewResidual& r : result.views) {
    std::printf("  %-32s rms %.3f px  max %.3f px%s%s\n",
                std::filesystem::path(r.source).filename().string().c_str(), r.rms_px, r.max_px,
                r.outlier ? "  OUTLIER" : "", r.used ? "" : " (dropped)");
    outliers += r.outlier ? 1 : 0;
  }
  std::printf("RMS reprojection error %.4f px; outlier threshold %.3f px (%zu flagged%s)\n",
              result.rms_px, result.outlier_threshold_px, outliers,
              outliers && !opt.drop_outliers ? "; --drop-outliers re-fits without them" : "");
  if (opt.drop_outliers && outliers)
    std::printf("RMS before dropping %.4f px\n", result.rms_before_drop_px);
  std::cout << describe_lens(result.lens) << "\n";

  save_lens_json(result.lens, a.out);
  std::cout << "wrote " << a.out << "\n";
  if (!a.report.empty()) {
    atomic_write_text(a.report, chessboard_report(result).dump(2) + "\n");
    std::cout << "wrote " << a.report << "\n";
  }
  if (!a.overlay_dir.empty()) {
    const std::vector<std::string> files = write_chessboard_overlays(result, a.overlay_dir);
    std::cout << "wrote " << files.size() << " overlays in " << a.overlay_dir << "\n";
  }
}
}  // namespace

void add_calibrate_chessboard_command(CLI::App& calibrate) {
  auto a = std::make_shared<ChessboardArgs>();
  CLI::App* cmd = calibrate.add_subcommand(
      "chessboard", "Calibrate from several chessboard views (OpenCV): Brown, rational or fisheye");
  cmd->add_option("--pattern", a->pattern, "Inner corners COLSxROWS (e.g. 9x6)")
      ->capture_default_str();
  cmd->add_option("--square", a->square, "Square side (any unit; sets the unit of the poses)")
      ->capture_default_str();
  cmd->add_option("--model", a->model, "brown (k1 k2 p1 p2 k3) | rational (k1..k6) | fisheye")
      ->check(CLI::IsMember(enum_names(kChessboardModelNames), CLI::ignore_case))
      ->capture_default_str();
  cmd->add_option("--detector", a->detector,
                  "auto (findChessboardCornersSB, else classic) | sb | classic")
      ->check(CLI::IsMember(enum_names(kChessboardDetectorNames), CLI::ignore_case))
      ->capture_default_str();
  auto* images = cmd->add_option("--images", a->images, "View image files")->expected(1, -1);
  auto* dir = cmd->add_option("--images-dir", a->images_dir,
                              "Folder of views (png jpg jpeg bmp tif tiff pgm ppm)");
  images->excludes(dir);
  cmd->add_option("--out", a->out, "Lens file to write (ldc JSON)")
      ->required()
      ->check(output_file());
  cmd->add_option("--report", a->report, "JSON report: per-view residuals, poses, corners")
      ->check(output_file());
  cmd->add_option("--overlay-dir", a->overlay_dir,
                  "Write <view>_overlay.png per view: corners and magnified residuals")
      ->check(output_dir());
  cmd->add_flag("--drop-outliers", a->drop_outliers, "Re-calibrate once without outlier views");
  cmd->add_option("--outlier-factor", a->outlier_factor,
                  "Outlier: view rms > max(F x median, median + 3 x 1.4826 x MAD)")
      ->capture_default_str();
  cmd->add_option("--min-views", a->min_views, "Fewer views with a detected board is an error")
      ->capture_default_str();
  cmd->add_flag("--zero-tangent", a->zero_tangent, "brown/rational: fix p1 = p2 = 0");
  cmd->add_flag("--fix-k3", a->fix_k3, "brown/rational: fix k3 = 0");
  cmd->callback([a]() { run(*a); });
}

}  // namespace cli
}  // namespace ldc

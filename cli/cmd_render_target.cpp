// SPDX-License-Identifier: Apache-2.0
// `ldc render-target`: a synthetic dots / chessboard / lines target through a lens, with truth.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calib/overlay.h"
#include "calib/target_renderer.h"
#include "cli/commands.h"
#include "host/lens/lens_io.h"
#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace cli {

void add_render_target_command(CLI::App& app);

namespace {
constexpr double kPi = 3.14159265358979323846;

struct RenderArgs {
  std::string kind = "chessboard";
  std::string lens;
  std::string size;
  std::string grid = "9x6";
  double pitch = 0;
  double feature = 0;
  std::vector<double> origin;
  double angle_deg = 0;
  std::vector<double> homography;
  bool bright = false;
  int supersample = 4;
  double blur = 0, noise = 0;
  std::uint64_t seed = 1;
  std::string out, truth;
};

/// "640x480" -> (640, 480); ldc::Error(kUsage) naming the option otherwise.
cv::Size parse_size(const std::string& text, const char* option, int minimum) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < minimum || h < minimum)
    throw Error(std::string(option) + " '" + text +
                    "': expected WxH with both >= " + std::to_string(minimum),
                Error::kUsage);
  return {w, h};
}

void run(const RenderArgs& a) {
  TargetSpec spec;
  if (a.kind == "dots") {
    spec.kind = TargetSpec::kDots;
  } else if (a.kind == "chessboard") {
    spec.kind = TargetSpec::kChessboard;
  } else if (a.kind == "lines") {
    spec.kind = TargetSpec::kLines;
  } else {
    throw Error("--kind " + a.kind + ": expected dots, chessboard or lines", Error::kUsage);
  }
  const cv::Size grid = parse_size(a.grid, "--grid", 1);
  spec.cols = grid.width;
  spec.rows = grid.height;
  spec.pitch_px = a.pitch;
  spec.feature_px =
      a.feature > 0 ? a.feature : (spec.kind == TargetSpec::kDots ? 0.25 : 0.1) * a.pitch;
  spec.angle_rad = a.angle_deg * kPi / 180.0;
  spec.bright_features = a.bright;

  LensModel lens;
  if (!a.lens.empty()) lens = load_lens(a.lens);
  cv::Size size;
  if (!a.size.empty()) {
    size = parse_size(a.size, "--size", 1);
  } else if (lens.image_width > 0 && lens.image_height > 0) {
    size = {lens.image_width, lens.image_height};
  } else {
    throw Error("--size is needed (" +
                    (a.lens.empty() ? std::string("no --lens") : a.lens + " has no image size") +
                    ")",
                Error::kUsage);
  }
  if (a.lens.empty()) {  // identity: a distortion-free pinhole
    lens.kind = LensKind::kBrown;
    lens.image_width = size.width;
    lens.image_height = size.height;
    lens.camera = {1000, 1000, 0.5 * (size.width - 1), 0.5 * (size.height - 1)};
  }
  if (a.origin.empty()) {
    spec.origin_x = 0.5 * (size.width - 1);
    spec.origin_y = 0.5 * (size.height - 1);
  } else if (a.origin.size() == 2) {
    spec.origin_x = a.origin[0];
    spec.origin_y = a.origin[1];
  } else {
    throw Error("--origin takes X,Y", Error::kUsage);
  }
  if (!a.homography.empty()) {
    if (a.homography.size() != 9)
      throw Error("--homography takes 9 numbers (row-major 3x3)", Error::kUsage);
    spec.homography = cv::Matx33d(a.homography.data());
  }
  RenderOptions opt;
  opt.supersample = a.supersample;
  opt.blur_sigma = a.blur;
  opt.noise_sigma = a.noise;
  opt.seed = a.seed;
  std::uint64_t seed = 0;
  const cv::Mat image = render_target(spec, lens, size.width, size.height, opt, &seed);
  write_image(a.out, image);
  std::printf("wrote %s: %dx%d %s %dx%d pitch %g px, through %s, seed %llu\n", a.out.c_str(),
              size.width, size.height, a.kind.c_str(), spec.cols, spec.rows, spec.pitch_px,
              a.lens.empty() ? "an identity lens" : a.lens.c_str(),
              static_cast<unsigned long long>(seed));

  if (!a.truth.empty()) {
    const std::vector<cv::Point2d> dist = target_features_distorted(spec, lens);
    const std::vector<cv::Point2d> und = target_features_undistorted(spec);
    nlohmann::json features = nlohmann::json::array();
    for (std::size_t i = 0; i < dist.size(); ++i) {
      const int c = static_cast<int>(i) % spec.cols, r = static_cast<int>(i) / spec.cols;
      const bool ok = std::isfinite(dist[i].x);
      features.push_back({{"col", c},
                          {"row", r},
                          {"distorted", ok ? nlohmann::json{dist[i].x, dist[i].y} : nullptr},
                          {"undistorted", {und[i].x, und[i].y}}});
    }
    nlohmann::json spec_json = {{"kind", a.kind},
                                {"cols", spec.cols},
                                {"rows", spec.rows},
                                {"pitch_px", spec.pitch_px},
                                {"feature_px", spec.feature_px},
                                {"origin", {spec.origin_x, spec.origin_y}},
                                {"angle_rad", spec.angle_rad},
                                {"bright_features", spec.bright_features}};
    if (spec.homography) spec_json["homography"] = a.homography;
    const nlohmann::json doc = {
        {"format", "ldc-target-truth"},
        {"version", 1},
        {"image", a.out},
        {"width", size.width},
        {"height", size.height},
        {"lens", a.lens.empty() ? nlohmann::json("identity") : nlohmann::json(a.lens)},
        {"lens_description", describe_lens(lens)},
        {"spec", spec_json},
        {"render",
         {{"supersample", opt.supersample},
          {"blur_sigma", opt.blur_sigma},
          {"noise_sigma", opt.noise_sigma},
          {"seed", seed}}},
        {"features", features}};
    atomic_write_text(a.truth, doc.dump(2) + "\n");
    std::cout << "wrote " << a.truth << " (" << dist.size() << " true feature positions)\n";
  }
}
}  // namespace

void add_render_target_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render-target",
      "Render a synthetic calibration target through a lens, with its true feature positions");
  cmd->add_option("--kind", a->kind, "dots | chessboard | lines")->capture_default_str();
  cmd->add_option("--lens", a->lens, "Lens file (default: distortion-free pinhole)");
  cmd->add_option("--size", a->size, "Image size WxH (default: the lens file's)");
  cmd->add_option("--grid", a->grid,
                  "Features COLSxROWS (chessboard: inner corners; lines: crossings)")
      ->capture_default_str();
  cmd->add_option("--pitch", a->pitch, "Feature spacing (chessboard square), undistorted px")
      ->required();
  cmd->add_option("--feature", a->feature,
                  "Dot radius / line width, px (default 0.25 / 0.1 x pitch)");
  cmd->add_option("--origin", a->origin, "Target centre X,Y in undistorted px (default: centre)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--angle", a->angle_deg, "In-plane rotation, degrees")->capture_default_str();
  cmd->add_option("--homography", a->homography,
                  "Plane -> undistorted px 3x3, 9 numbers row-major (perspective pose)")
      ->delimiter(',')
      ->expected(9);
  cmd->add_flag("--bright", a->bright, "Bright features on a dark background");
  cmd->add_option("--supersample", a->supersample, "Samples per pixel per axis (1..16)")
      ->capture_default_str();
  cmd->add_option("--blur", a->blur, "Gaussian blur sigma, px")->capture_default_str();
  cmd->add_option("--noise", a->noise, "Gaussian noise sigma, grey levels")->capture_default_str();
  cmd->add_option("--seed", a->seed, "Noise seed (0 = random, printed)")->capture_default_str();
  cmd->add_option("--out", a->out, "Image to write (format from the extension)")
      ->required()
      ->check(output_image());
  cmd->add_option("--truth", a->truth, "JSON with the true feature positions");
  cmd->callback([a]() { run(*a); });
}

}  // namespace cli
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// `ldc correct`: one image through the bit-accurate HLS model (or the cycle-level RTL model),
// with an error report.
#include <iostream>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "cli/commands.h"
#include "host/flows/correct.h"
#include "host/util/error.h"
#include "rtl_model/rtl_runner.h"

namespace ldc {
namespace cli {

namespace {
struct CorrectArgs {
  std::string config, in, out, report, model = "hls";
};
}  // namespace

void add_correct_command(CLI::App& app) {
  auto a = std::make_shared<CorrectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "correct", "Correct an image with the bit-accurate core model; report error vs f64");
  cmd->add_option("--config", a->config, "core.json written by ldc generate")->required();
  cmd->add_option("--in", a->in, "Input image (PNG/PGM/PPM/TIFF/JPEG; 8/16-bit, mono/RGB)")
      ->required();
  cmd->add_option("--out", a->out, "Corrected image (format from the extension)")
      ->required()
      ->check(output_image());
  cmd->add_option("--report", a->report, "Write a JSON report (error statistics, N, L, memory)")
      ->check(output_file());
  cmd->add_option(
         "--model", a->model,
         "Which model runs the frame: hls (C simulation) or rtl (cycle-level model; same pixels)")
      ->capture_default_str()
      ->check(CLI::IsMember({"hls", "rtl"}));
  cmd->callback([a]() {
    CorrectOptions opt;
    opt.model_name = a->model;
    // The loaded-core overload: a poly/radial/mesh core runs the cycle model's own generator
    // block (registers, table, s_axis_mesh), not the LUT the host generated from it.
    if (a->model == "rtl")
      opt.runner = [](const cv::Mat& src, PixelKind kind, const LoadedCore& core) {
        return run_rtl_model(src, kind, core);
      };
    opt.config = a->config;
    opt.input = a->in;
    opt.output = a->out;
    opt.report = a->report;
    const CorrectResult r = correct_image(opt);
    std::cout << r.summary;
    if (r.hardware_error)
      throw Error("the core raised status " + r.status_names + " (output written anyway)",
                  Error::kHardware);
  });
}

}  // namespace cli
}  // namespace ldc

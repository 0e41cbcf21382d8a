// SPDX-License-Identifier: Apache-2.0
// Correction of one image through the HLS model, with statistics against the f64 reference.
#include "host/flows/correct.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "hls/ldc_config.h"
#include "host/analysis/reference.h"
#include "host/util/error.h"
#include "host/util/file_util.h"
#include "host/util/image_io.h"

namespace ldc {
using nlohmann::json;

json to_json(const PixelErrorStats& s) {
  return json{{"max_abs", s.max_abs},
              {"mean_abs", s.mean_abs},
              {"frac_not_correctly_rounded", s.frac_not_correctly_rounded},
              {"samples", s.samples},
              {"not_correctly_rounded", s.not_correctly_rounded},
              {"histogram_abs_diff_from_rounded_0_1_2_3plus", s.histogram}};
}

json to_json(const CoordErrorStats& s) {
  return json{{"max", s.max},     {"mean", s.mean},       {"rms", s.rms},
              {"count", s.count}, {"worst_u", s.worst_u}, {"worst_v", s.worst_v}};
}

json to_json(const CoreStatusHost& s) {
  return json{{"flags", s.flags},
              {"flag_names", status_flag_names(s.flags)},
              {"schedule_violations", s.schedule_violations},
              {"outside_pixels", s.outside_pixels},
              {"partial_pixels", s.partial_pixels},
              {"stream_errors", s.stream_errors},
              {"in_pixels", s.in_pixels},
              {"out_pixels", s.out_pixels},
              {"cycles", s.cycles}};
}

cv::Mat image_for_format(const cv::Mat& img, PixelKind kind, const std::string& origin) {
  cv::Mat out;
  switch (kind) {
    case PixelKind::kMono8:
      // A colour image into a mono core is refused, not silently converted to grey.
      if (img.depth() != CV_8U || img.channels() != 1) break;
      return img;
    case PixelKind::kRgb8:
      if (img.depth() != CV_8U) break;
      if (img.channels() == 1)
        cv::cvtColor(img, out, cv::COLOR_GRAY2BGR);
      else
        out = img;
      return out;
    case PixelKind::kMono10:
    case PixelKind::kMono12:
      if (img.depth() != CV_16U || img.channels() != 1) break;
      return img;
  }
  throw Error(origin + ": image (" + std::to_string(img.channels()) + " channel(s), " +
                  (img.depth() == CV_8U ? "8" : "16") + "-bit) cannot feed pixel format " +
                  pixel_kind_name(kind),
              Error::kInput);
}

CorrectResult correct_image(const CorrectOptions& opt) {
  const LoadedCore core = load_core(opt.config);
  cv::Mat img = read_image(opt.input);
  const PixelKind kind = core.pixel ? *core.pixel : pixel_kind_for_image(img);
  img = image_for_format(img, kind, opt.input);
  if (img.cols != core.src_width || img.rows != core.src_height)
    throw Error(opt.input + ": image is " + std::to_string(img.cols) + "x" +
                    std::to_string(img.rows) + " but the core was generated for " +
                    std::to_string(core.src_width) + "x" + std::to_string(core.src_height),
                Error::kInput);
  const int max_value = (1 << pixel_bits(kind)) - 1;
  if (core.regs.border > static_cast<std::uint32_t>(max_value))
    throw Error(opt.config + ": border value " + std::to_string(core.regs.border) +
                    " does not fit " + pixel_kind_name(kind),
                Error::kInput);

  const HlsRun run =
      opt.runner ? opt.runner(img, kind, core) : run_hls_model(img, kind, core.lut, core.regs);
  if (run.lut_words_left != 0 || run.video_beats_left != 0 || run.reads_while_empty != 0)
    throw Error("internal: stream accounting mismatch (LUT left " +
                    std::to_string(run.lut_words_left) + ", video left " +
                    std::to_string(run.video_beats_left) + ", empty reads " +
                    std::to_string(run.reads_while_empty) + ")",
                Error::kHardware);

  const DenseMap exact = exact_map_of(core);
  const cv::Mat ref = reference_remap(img, exact, static_cast<double>(core.regs.border));
  const PixelErrorStats px = pixel_error_stats(run.image, ref, max_value);
  const CoordErrorStats coord =
      coord_error_stats_in_source(exact, lut_to_map(core.lut), core.src_width, core.src_height);

  CorrectResult res;
  res.image = run.image;
  const std::uint32_t benign = hw::kStatusOutside | hw::kStatusPartialBorder;
  res.hardware_error = (run.status.flags & ~benign) != 0;
  res.status_names = status_flag_names(run.status.flags);
  res.report = json{{"format", "ldc-correct-report"},
                    {"version", 1},
                    {"model", opt.model_name},
                    {"config", opt.config},
                    {"input", opt.input},
                    {"output", opt.output},
                    {"pixel_format", pixel_kind_name(kind)},
                    {"precision", core.config.at("precision")},
                    {"status", to_json(run.status)},
                    {"pixel_error_vs_f64", to_json(px)},
                    {"coord_error_px", to_json(coord)},
                    {"line_buffer", core.config.at("line_buffer")},
                    {"memory", core.config.at("memory")},
                    {"lut_format", core.config.at("lut_format")}};
  std::ostringstream s;
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "ldc correct (%s model): %dx%d %s, precision %s, status %s\n"
      "  pixel error vs f64 reference: max %.3f, mean %.4f, %.3f %% not correctly "
      "rounded\n"
      "  LUT coordinate error: max %.5f px, mean %.5f px\n",
      opt.model_name.c_str(), run.image.cols, run.image.rows, pixel_kind_name(kind).c_str(),
      core.config.at("precision").get<std::string>().c_str(), res.status_names.c_str(), px.max_abs,
      px.mean_abs, 100.0 * px.frac_not_correctly_rounded, coord.max, coord.mean);
  s << buf << "  line buffer N = " << core.regs.line_rows
    << " rows, latency L = " << core.regs.latency_rows << " rows; LUT "
    << core.config["memory"]["lut_bits"] << " bits (" << core.config["lut_format"]["word_bits"]
    << " bits/pixel)\n";
  res.summary = s.str();
  if (!opt.output.empty()) write_image(opt.output, run.image);
  if (!opt.report.empty()) atomic_write_text(opt.report, res.report.dump(2) + "\n");
  return res;
}

}  // namespace ldc

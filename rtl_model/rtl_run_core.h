// SPDX-License-Identifier: Apache-2.0
// The body of rtl::run_rtl as a template on the core type, so a core with the cycle model's API
// (the Verilated RTL in lockstep with the model, rtl/cosim/verilog_core.h) runs the same images,
// timing, patterns and register readback.
#pragma once

#include <algorithm>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "host/hw/regmap.h"
#include "host/util/error.h"
#include "rtl_model/rtl_drivers.h"
#include "rtl_model/rtl_runner.h"

namespace ldc {
namespace rtl {
namespace run_detail {

/// OpenCV BGR -> UG934 channel order (0 = G, 1 = B, 2 = R) and back.
constexpr int kFromBgr[3] = {1, 0, 2};

template <class Px>
std::vector<typename PixelPack<Px>::Tdata> image_to_tdata(const cv::Mat& src) {
  using Tdata = typename PixelPack<Px>::Tdata;
  std::vector<Tdata> out(static_cast<std::size_t>(src.cols) * static_cast<std::size_t>(src.rows));
  const int max_sample = static_cast<int>(Px::kMaxSample);
  std::size_t k = 0;
  for (int v = 0; v < src.rows; ++v)
    for (int u = 0; u < src.cols; ++u, ++k) {
      std::uint32_t d = 0;
      for (int c = 0; c < Px::kChannels; ++c) {
        int s;
        if (Px::kChannels == 3)
          s = src.at<cv::Vec3b>(v, u)[kFromBgr[c]];
        else if (src.depth() == CV_16U)
          s = src.at<std::uint16_t>(v, u);
        else
          s = src.at<std::uint8_t>(v, u);
        if (s > max_sample)
          throw Error("sample value " + std::to_string(s) + " at (" + std::to_string(u) + ", " +
                          std::to_string(v) + ") exceeds the " + std::to_string(Px::kBits) +
                          "-bit pixel format",
                      Error::kInput);
        d |= static_cast<std::uint32_t>(s) << (c * Px::kPadBits);
      }
      out[k] = static_cast<Tdata>(d);
    }
  return out;
}

template <class Px>
cv::Mat tdata_to_image(const std::vector<typename PixelPack<Px>::Tdata>& data, int w, int h) {
  const int type = Px::kChannels == 3 ? CV_8UC3 : (Px::kBits > 8 ? CV_16UC1 : CV_8UC1);
  cv::Mat img(h, w, type);
  std::size_t k = 0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u, ++k) {
      const std::uint32_t d = static_cast<std::uint32_t>(data[k]);
      for (int c = 0; c < Px::kChannels; ++c) {
        const std::uint32_t s = (d >> (c * Px::kPadBits)) & Px::kMaxSample;
        if (Px::kChannels == 3)
          img.at<cv::Vec3b>(v, u)[kFromBgr[c]] = static_cast<std::uint8_t>(s);
        else if (Px::kBits > 8)
          img.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(s);
        else
          img.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(s);
      }
    }
  return img;
}

inline std::uint64_t auto_bound(const std::vector<cv::Mat>& frames, const QuantizedLut& lut,
                                const CoreRegisters& regs, const RtlRunOptions& opt) {
  const std::int64_t line =
      std::max<std::int64_t>({opt.timing.line_total(), frames[0].cols, lut.width}) + 8;
  const std::int64_t rows = std::max<std::int64_t>(opt.timing.frame_lines(), frames[0].rows) +
                            regs.latency_rows + lut.height + 4;
  const double rate = std::max(1e-3, std::min({opt.out_ready.duty(), opt.lut_valid_probability,
                                               opt.mesh_valid_probability}));
  const double clocks = static_cast<double>(frames.size() + 2) * static_cast<double>(line * rows);
  return static_cast<std::uint64_t>(2.0 * clocks / rate) + 100000u + 2u * opt.mesh_starve_clocks;
}

/// Plays `frames` through `Core` (RtlCore<Px, Precision>, or a core with its API and
/// constructor such as the co-simulation's LockstepCore) behind the rtl_model drivers: the body
/// of run_rtl once its arguments are checked (check_run_args).
template <class Px, class Core>
RtlRunResult run_core(const std::vector<cv::Mat>& frames, const QuantizedLut& lut,
                      const CoreRegisters& regs, const RtlRunOptions& opt) {
  const int w = frames[0].cols, h = frames[0].rows;
  const GeneratorConfig& gen = opt.generator;
  const bool use_gen = gen.source != CoordSource::kLutStream;
  RtlParams params = opt.params;
  params.coord_source = gen.source;
  Harness<Core> hs(params, opt.timing, lut.width, lut.height, opt.out_ready);
  if (!opt.vcd_path.empty()) hs.core.open_trace(opt.vcd_path);
  hs.reset();
  hs.lut.load(lut.x, lut.y, lut.format.coord_bits, use_gen ? 0 : static_cast<int>(frames.size()));
  hs.lut.set_valid_probability(opt.lut_valid_probability, opt.lut_seed);
  if (use_gen) {
    // Generator registers and the radial table: shadow writes, committed with the core's below.
    for (std::size_t k = 0; k < gen.fields.size(); ++k)
      hs.write_reg(kRegGenBase + 4u * static_cast<std::uint32_t>(k), gen.fields[k]);
    for (std::size_t k = 0; k < gen.table.size(); ++k)
      hs.write_reg(kRegTableBase + 4u * static_cast<std::uint32_t>(k), gen.table[k]);
    if (gen.source == CoordSource::kMesh) {
      hs.mesh.load(gen.mesh, static_cast<int>(frames.size()));
      hs.mesh.set_valid_probability(opt.mesh_valid_probability, opt.lut_seed + 1u);
      hs.mesh.set_starve(hs.core.cycle() + opt.mesh_starve_from, opt.mesh_starve_clocks);
    }
  }

  RegisterSet r;
  r.in_width = w;
  r.in_height = h;
  r.out_width = lut.width;
  r.out_height = lut.height;
  r.line_rows = regs.line_rows;
  r.latency_rows = regs.latency_rows;
  r.border_word = PixelPack<Px>::splat(regs.border);
  hs.configure(r);
  // The source starts once the core is configured and enabled.
  for (const cv::Mat& f : frames) {
    typename VideoSource<Core>::Frame sf;
    sf.width = w;
    sf.height = h;
    sf.pixels = image_to_tdata<Px>(f);
    hs.video.add_frame(std::move(sf));
  }

  RtlRunResult res;
  const std::uint64_t bound = opt.max_cycles ? opt.max_cycles : auto_bound(frames, lut, regs, opt);
  res.finished = hs.run_until_idle(bound);

  std::uint8_t resp = 0;
  res.flags = hs.read_reg(kRegStatus, &resp);
  res.status.flags = res.flags;
  res.status.schedule_violations = hs.read_reg(kRegScheduleViolations);
  res.status.outside_pixels = hs.read_reg(kRegOutsidePixels);
  res.status.partial_pixels = hs.read_reg(kRegPartialPixels);
  res.status.stream_errors = hs.read_reg(kRegStreamErrors);
  res.status.in_pixels = hs.read_reg(kRegInPixels);
  res.status.out_pixels = hs.read_reg(kRegOutPixels);
  res.status.cycles = hs.read_reg(kRegCycles);
  res.stats = hs.core.stats();
  res.cycles = hs.core.cycle();
  res.source_stall_cycles = hs.video.stall_cycles();
  res.framing_errors = hs.sink.framing_errors();
  res.lut_words_left = use_gen ? hs.mesh.words_left() : hs.lut.words_left();
  res.video_beats_left = static_cast<std::size_t>(hs.video.beats_left());
  const std::size_t complete = hs.sink.complete_frames();
  for (std::size_t i = 0; i < complete; ++i)
    res.frames.push_back(tdata_to_image<Px>(hs.sink.frames()[i], lut.width, lut.height));
  hs.core.close_trace();
  return res;
}

}  // namespace run_detail
}  // namespace rtl
}  // namespace ldc

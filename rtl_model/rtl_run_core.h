// SPDX-License-Identifier: Apache-2.0
// The body of rtl::run_rtl as a template on the core type, so a core with the cycle model's API
// (the Verilated RTL in lockstep with the model, rtl/cosim/verilog_core.h) runs the same images,
// timing, patterns and register readback.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <opencv2/core.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "host/hw/regmap.h"
#include "host/util/error.h"
#include "rtl_model/rtl_drivers.h"
#include "rtl_model/rtl_runner.h"
#include "rtl_model/rtl_tone.h"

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

/// No tone block behind the core.
struct NoTone {};

/// The tone block's m_axis as the ports a VideoSink reads.
template <class Tone>
struct ToneView {
  using Tdata = typename Tone::OutTdata;
  Tdata m_axis_video_tdata = 0;
  std::uint8_t m_axis_video_tvalid = 0, m_axis_video_tready = 0, m_axis_video_tuser = 0,
               m_axis_video_tlast = 0;
};

/// RtlTone behind the core, with its sink (the display) and the result registers per frame.
template <class Tone>
struct ToneChain {
  Tone tone;
  ToneView<Tone> view;
  VideoSink<ToneView<Tone>> sink;
  std::vector<ToneStatsRegisters> stats;
  /// Clocks of the first beat accepted at the tone block's s_axis (the core's first output
  /// beat) and at its m_axis (the display's first beat); 0 until seen. Beats out of the block.
  std::uint64_t first_in_clock = 0, first_out_clock = 0, out_beats = 0;
  bool seen_in = false, seen_out = false;
  ToneChain(int w, int h, const ReadyPattern& ready) : sink(w, h, ready) {}

  bool drained() const { return !tone.m_axis_tvalid; }
  // Harness::step's stage hooks: the display's ready into the block, the block's into the core.
  template <class Core>
  void drive(Harness<Core>& hs) {
    sink.drive(view);
    tone.m_axis_tready = view.m_axis_video_tready != 0;
    hs.core.m_axis_video_tready = tone.s_axis_tready ? 1 : 0;
  }
  // The block's inputs from the core's ports (its output and, on the tap, its accepted input).
  template <class Core>
  void wire(Harness<Core>& hs, bool in_accepted) {
    const Core& core = hs.core;
    tone.s_axis_tdata = static_cast<typename Tone::InTdata>(core.m_axis_video_tdata);
    tone.s_axis_tvalid = core.m_axis_video_tvalid != 0;
    tone.s_axis_tuser = core.m_axis_video_tuser != 0;
    tone.s_axis_tlast = core.m_axis_video_tlast != 0;
    tone.tap_valid = in_accepted;
    tone.tap_tdata = static_cast<typename Tone::InTdata>(core.s_axis_video_tdata);
    tone.tap_tuser = core.s_axis_video_tuser != 0;
    view.m_axis_video_tvalid = tone.m_axis_tvalid ? 1 : 0;
    view.m_axis_video_tdata = tone.m_axis_tdata;
    view.m_axis_video_tuser = tone.m_axis_tuser ? 1 : 0;
    view.m_axis_video_tlast = tone.m_axis_tlast ? 1 : 0;
    const std::uint64_t now = core.cycle();
    if (!seen_in && tone.s_axis_tvalid && tone.s_axis_tready) {
      seen_in = true;
      first_in_clock = now;
    }
    if (tone.m_axis_tvalid && tone.m_axis_tready) {
      if (!seen_out) first_out_clock = now;
      seen_out = true;
      ++out_beats;
    }
    sink.capture(view);
  }
  void tick() {
    tone.tick();
    tone.tbl_wr_en = false;
    tone.commit = false;
  }
  /// One clock of the core with the tone block in lockstep behind it (Harness::step's stage).
  template <class Core>
  void step(Harness<Core>& hs) {
    hs.step(*this);
    if (tone.result_frames != stats.size()) {
      ToneStatsRegisters r;
      r.histogram = tone.result_histogram;
      r.sum_luma10 = tone.result_sum_luma10;
      r.min_luma10 = tone.result_min_luma10;
      r.max_luma10 = tone.result_max_luma10;
      r.contrast_sum10 = tone.result_contrast_sum10;
      r.block_count = tone.result_block_count;
      r.pixels = tone.result_pixels;
      r.frames = tone.result_frames;
      stats.push_back(r);
    }
  }
  /// The output frame k as an image: CV_8U for 8-bit output, else CV_16U; BGR for RGB.
  cv::Mat image(std::size_t k, int w, int h) const {
    constexpr int kCh = Tone::PxOut::kChannels;
    constexpr int kOut = Tone::PxOut::kBits;
    cv::Mat img(h, w, CV_MAKETYPE(kOut == 8 ? CV_8U : CV_16U, kCh));
    std::size_t i = 0;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u, ++i) {
        const std::uint32_t word = Tone::unpack_out(sink.frames()[k][i]);
        for (int c = 0; c < kCh; ++c) {
          const std::uint32_t sample = (word >> (c * kOut)) & ((1u << kOut) - 1u);
          const int oc = kCh == 3 ? kFromBgr[c] : 0;  // the permutation is its own inverse
          if (kOut == 8)
            img.ptr<std::uint8_t>(v)[u * kCh + oc] = static_cast<std::uint8_t>(sample);
          else
            img.ptr<std::uint16_t>(v)[u * kCh + oc] = static_cast<std::uint16_t>(sample);
        }
      }
    return img;
  }
};

/// The host side of the tone closed loop (ToneSetup::next_tables): when a frame's result
/// registers are latched, the host computes the next tables and, `host_latency` clocks later,
/// writes them through the table port one entry per clock and strobes COMMIT. A job waits while
/// an earlier COMMIT has not yet met its SOF (the block would refuse the writes), so no frame
/// ever sees a half-written curve; a late job simply takes effect one frame later.
class ToneLoopDriver {
 public:
  ToneLoopDriver(const ToneSetup& setup, int entries, int tables, RtlRunResult& res)
      : setup_(setup), entries_(entries), tables_(tables), res_(res) {}

  /// Sets the table-port inputs for the clock `now` (before the edge).
  template <class ToneT>
  void drive(ToneT& t, std::uint64_t now) {
    if (jobs_.empty() || armed_ || now < jobs_.front().start) return;
    Job& j = jobs_.front();
    if (!j.started) {
      j.started = true;
      j.update.first_write = now;
    }
    if (j.sel < j.tables.size()) {
      t.tbl_wr_en = true;
      t.tbl_wr_sel = static_cast<int>(j.sel);
      t.tbl_wr_addr = static_cast<int>(j.k);
      t.tbl_wr_data = j.tables[j.sel][j.k];
      if (++j.k == j.tables[j.sel].size()) {
        ++j.sel;
        j.k = 0;
      }
      return;
    }
    t.commit = true;
    j.update.committed_at = now;
    j.update.applies_to = sofs_;
    armed_ = true;
    res_.tone_updates.push_back(j.update);
    jobs_.pop_front();
  }

  /// After the edge of clock `now`: `sof` = the block accepted a frame's first beat.
  void after_edge(bool sof, const std::vector<ToneStatsRegisters>& stats, std::uint64_t now) {
    if (sof) {
      res_.tone_sof_clocks.push_back(now);
      ++sofs_;
      armed_ = false;  // the swap happened at this SOF (or no COMMIT was waiting)
    }
    if (!setup_.next_tables) return;
    while (handled_ < stats.size()) {
      Job j;
      j.tables = setup_.next_tables(stats[handled_]);
      check(j.tables);
      j.update.stats_frame = handled_;
      j.update.latched_at = now;
      j.start = now + 1 + setup_.host_latency;
      jobs_.push_back(std::move(j));
      ++handled_;
    }
  }

 private:
  struct Job {
    std::vector<std::vector<std::uint16_t>> tables;
    ToneUpdate update;
    std::uint64_t start = 0;
    std::size_t sel = 0, k = 0;
    bool started = false;
  };
  void check(const std::vector<std::vector<std::uint16_t>>& tables) const {
    if (tables.size() != static_cast<std::size_t>(tables_))
      throw Error("tone closed loop: the host gave " + std::to_string(tables.size()) +
                      " table(s), the block holds " + std::to_string(tables_),
                  Error::kUsage);
    for (const std::vector<std::uint16_t>& tb : tables) {
      if (tb.size() != static_cast<std::size_t>(entries_))
        throw Error("tone closed loop: a table needs " + std::to_string(entries_) + " entries",
                    Error::kUsage);
      for (std::uint16_t e : tb)
        if (e >> setup_.out_bits)
          throw Error(
              "tone closed loop: an entry exceeds " + std::to_string(setup_.out_bits) + " bits",
              Error::kUsage);
    }
  }
  const ToneSetup& setup_;
  int entries_, tables_;
  RtlRunResult& res_;
  std::deque<Job> jobs_;
  bool armed_ = false;
  std::size_t sofs_ = 0, handled_ = 0;
};

/// Runs the frames with the tone block in lockstep behind the core and collects the tone block's
/// frames and registers. The table is written through its port and committed before the frames
/// start: the swap then happens at frame 0's SOF (a commit after that SOF would wait a frame).
template <class ToneT, class Core, class AddFrames>
void run_with_tone(Harness<Core>& hs, const QuantizedLut& lut, int w, int h, std::uint64_t bound,
                   const RtlRunOptions& opt, AddFrames add_frames, RtlRunResult& res) {
  ToneChain<ToneT> chain(lut.width, lut.height, opt.out_ready);
  ToneT& t = chain.tone;
  t.width = lut.width;
  t.height = lut.height;
  t.tap_width = w;
  t.tap_height = h;
  t.bypass = opt.tone.bypass;
  t.stats_tap = opt.tone.stats_tap_input;
  // The table port, one entry per clock, then COMMIT: the swap happens at the first SOF.
  for (std::size_t sel = 0; sel < opt.tone.tables.size(); ++sel)
    for (std::size_t k = 0; k < opt.tone.tables[sel].size(); ++k) {
      t.tbl_wr_en = true;
      t.tbl_wr_sel = static_cast<int>(sel);
      t.tbl_wr_addr = static_cast<int>(k);
      t.tbl_wr_data = opt.tone.tables[sel][k];
      chain.step(hs);
    }
  t.commit = true;
  chain.step(hs);
  add_frames();
  auto done = [&]() {
    return hs.video.done() && hs.core.idle() && !hs.axil.busy() && chain.drained();
  };
  const std::uint64_t stop = hs.core.cycle() + bound;
  ToneLoopDriver loop(opt.tone, ToneT::kEntries, ToneT::kTables, res);
  while (hs.core.cycle() < stop && !done()) {
    const std::uint64_t now = hs.core.cycle();
    loop.drive(t, now);
    const bool ready = t.s_axis_tready;  // registered: the value of this clock
    chain.step(hs);
    loop.after_edge(ready && t.s_axis_tvalid && t.s_axis_tuser, chain.stats, now);
  }
  res.finished = done();
  for (std::size_t i = 0; i < chain.sink.complete_frames(); ++i)
    res.tone_frames.push_back(chain.image(i, lut.width, lut.height));
  res.tone_stats = chain.stats;
  res.tone_flags = chain.tone.flags;
  res.tone_first_in_clock = chain.first_in_clock;
  res.tone_first_out_clock = chain.first_out_clock;
  res.tone_out_beats = chain.out_beats;
  res.tone_table_write_clocks = [&] {
    std::uint64_t n = 1;  // + the COMMIT clock
    for (const std::vector<std::uint16_t>& tb : opt.tone.tables) n += tb.size();
    return n;
  }();
  res.framing_errors += chain.sink.framing_errors();
}

/// Plays `frames` through `Core` (RtlCore<Px, Precision>, or a core with its API and
/// constructor such as the co-simulation's LockstepCore) behind the rtl_model drivers: the body
/// of run_rtl once its arguments are checked (check_run_args).
template <class Px, class Core, class ToneT = NoTone>
RtlRunResult run_core(const std::vector<cv::Mat>& frames, const QuantizedLut& lut,
                      const CoreRegisters& regs, const RtlRunOptions& opt) {
  constexpr bool kTone = !std::is_same<ToneT, NoTone>::value;
  const int w = frames[0].cols, h = frames[0].rows;
  const GeneratorConfig& gen = opt.generator;
  const bool use_gen = gen.source != CoordSource::kLutStream;
  RtlParams params = opt.params;
  params.coord_source = gen.source;
  Harness<Core> hs(params, opt.timing, lut.width, lut.height, opt.out_ready);
  if (!opt.vcd_path.empty()) hs.core.open_trace(opt.vcd_path);
  hs.reset();
  // Each raw coordinate in the core's Q{I}.{F} field (a LUT with fewer integer bits is
  // sign-extended, which keeps every value).
  hs.lut.load(lut.x, lut.y, Core::Lut::kCoordBits, use_gen ? 0 : static_cast<int>(frames.size()));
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
  // The source starts once the core is configured and enabled (and a tone block's table is
  // written and committed).
  auto add_frames = [&]() {
    for (const cv::Mat& f : frames) {
      typename VideoSource<Core>::Frame sf;
      sf.width = w;
      sf.height = h;
      sf.pixels = image_to_tdata<Px>(f);
      hs.video.add_frame(std::move(sf));
    }
  };

  RtlRunResult res;
  const std::uint64_t bound = opt.max_cycles ? opt.max_cycles : auto_bound(frames, lut, regs, opt);
  if constexpr (kTone) {
    run_with_tone<ToneT>(hs, lut, w, h, bound, opt, add_frames, res);
  } else {
    add_frames();
    res.finished = hs.run_until_idle(bound);
  }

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
  // The other counters and evidence registers (dropped beats .. generator latency), read back
  // after the figures above so that a lockstep core (the co-simulation) compares them as well:
  // the read data port is compared every clock, and only registers that are read are seen.
  for (std::uint32_t a = kRegDroppedBeats; a <= kRegGenLatency; a += 4) hs.read_reg(a);
  res.source_stall_cycles = hs.video.stall_cycles();
  res.framing_errors += hs.sink.framing_errors();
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

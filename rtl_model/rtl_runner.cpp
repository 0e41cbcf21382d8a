// SPDX-License-Identifier: Apache-2.0
// Host driver of the cycle model: images <-> AXI4-Stream beats, timing, status readback.
#include "rtl_model/rtl_runner.h"

#include <algorithm>
#include <memory>
#include <type_traits>

#include "hls/ldc_types.h"
#include "host/flows/generate.h"
#include "host/hw/regmap.h"
#include "host/util/error.h"
#include "rtl_model/rtl_core.h"
#include "rtl_model/rtl_drivers.h"
#include "rtl_model/rtl_tone.h"

namespace ldc {
namespace rtl {

int image_type_of(PixelKind kind) {
  return kind == PixelKind::kRgb8 ? CV_8UC3 : kind == PixelKind::kMono8 ? CV_8UC1 : CV_16UC1;
}

void check_image(const cv::Mat& src, PixelKind kind) {
  const int want = image_type_of(kind);
  if (src.type() != want)
    throw Error("image type does not match pixel format " + pixel_kind_name(kind) +
                    (want == CV_16UC1  ? " (needs a 16-bit single-channel image)"
                     : want == CV_8UC3 ? " (needs an 8-bit 3-channel image)"
                                       : " (needs an 8-bit single-channel image)"),
                Error::kInput);
  if (src.cols < 2 || src.rows < 2) throw Error("image smaller than 2x2", Error::kInput);
}

namespace {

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

std::uint64_t auto_bound(const std::vector<cv::Mat>& frames, const QuantizedLut& lut,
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
  ToneChain(int w, int h, const ReadyPattern& ready) : sink(w, h, ready) {}

  bool drained() const { return !tone.m_axis_tvalid; }
  /// One clock of the core with the tone block in lockstep behind it.
  template <class Core>
  void step(Harness<Core>& hs) {
    Core& core = hs.core;
    hs.video.drive(core);
    hs.lut.drive(core);
    hs.mesh.drive(core);
    sink.drive(view);
    tone.m_axis_tready = view.m_axis_video_tready != 0;
    core.m_axis_video_tready = tone.s_axis_tready ? 1 : 0;
    hs.axil.drive(core);
    const bool in_acc = core.s_axis_video_tvalid && core.s_axis_video_tready;
    const bool lut_acc = core.s_axis_lut_tvalid && core.s_axis_lut_tready;
    const bool mesh_acc = core.s_axis_mesh_tvalid && core.s_axis_mesh_tready;
    tone.s_axis_tdata = static_cast<typename Tone::InTdata>(core.m_axis_video_tdata);
    tone.s_axis_tvalid = core.m_axis_video_tvalid != 0;
    tone.s_axis_tuser = core.m_axis_video_tuser != 0;
    tone.s_axis_tlast = core.m_axis_video_tlast != 0;
    tone.tap_valid = in_acc;
    tone.tap_tdata = static_cast<typename Tone::InTdata>(core.s_axis_video_tdata);
    tone.tap_tuser = core.s_axis_video_tuser != 0;
    view.m_axis_video_tvalid = tone.m_axis_tvalid ? 1 : 0;
    view.m_axis_video_tdata = tone.m_axis_tdata;
    view.m_axis_video_tuser = tone.m_axis_tuser ? 1 : 0;
    view.m_axis_video_tlast = tone.m_axis_tlast ? 1 : 0;
    sink.capture(view);
    hs.sink.capture(core);  // the corrected frame, before the curve
    hs.axil.sample(core);
    core.tick();
    tone.tick();
    tone.tbl_wr_en = false;
    tone.commit = false;
    hs.video.after_edge(in_acc);
    hs.lut.after_edge(lut_acc);
    hs.mesh.after_edge(mesh_acc);
    hs.axil.after_edge();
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
  while (hs.core.cycle() < stop && !done()) chain.step(hs);
  res.finished = done();
  for (std::size_t i = 0; i < chain.sink.complete_frames(); ++i)
    res.tone_frames.push_back(chain.image(i, lut.width, lut.height));
  res.tone_stats = chain.stats;
  res.tone_flags = chain.tone.flags;
  res.framing_errors += chain.sink.framing_errors();
}

template <class Px, class Precision, class ToneT = NoTone>
RtlRunResult run_typed(const std::vector<cv::Mat>& frames, const QuantizedLut& lut,
                       const CoreRegisters& regs, const RtlRunOptions& opt) {
  constexpr bool kTone = !std::is_same<ToneT, NoTone>::value;
  using Core = RtlCore<Px, Precision>;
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

template <class Px, class Precision, int kOut>
RtlRunResult run_tone_out(const std::vector<cv::Mat>& frames, const QuantizedLut& lut,
                          const CoreRegisters& regs, const RtlRunOptions& opt) {
  if (opt.tone.per_channel) {
    if constexpr (Px::kChannels == 3)
      return run_typed<Px, Precision, RtlTone<Px, kOut, true>>(frames, lut, regs, opt);
    throw Error("tone block: per-channel tables need an RGB core", Error::kUsage);
  }
  return run_typed<Px, Precision, RtlTone<Px, kOut, false>>(frames, lut, regs, opt);
}

/// The core alone, or with the tone block of opt.tone behind it.
template <class Px, class Precision>
RtlRunResult run_chain(const std::vector<cv::Mat>& frames, const QuantizedLut& lut,
                       const CoreRegisters& regs, const RtlRunOptions& opt) {
  if (opt.tone.tables.empty()) return run_typed<Px, Precision>(frames, lut, regs, opt);
  const std::size_t want_tables = opt.tone.per_channel ? 3u : 1u;
  if (opt.tone.tables.size() != want_tables)
    throw Error("tone block: " + std::to_string(want_tables) + " table(s) expected", Error::kUsage);
  for (const std::vector<std::uint16_t>& t : opt.tone.tables) {
    if (t.size() != (std::size_t{1} << Px::kBits))
      throw Error("tone block: a table needs " + std::to_string(1 << Px::kBits) + " entries",
                  Error::kUsage);
    for (const std::uint16_t e : t)
      if (e >> opt.tone.out_bits)
        throw Error("tone block: an entry exceeds " + std::to_string(opt.tone.out_bits) + " bits",
                    Error::kUsage);
  }
  switch (opt.tone.out_bits) {
    case 8:
      return run_tone_out<Px, Precision, 8>(frames, lut, regs, opt);
    case 9:
      return run_tone_out<Px, Precision, 9>(frames, lut, regs, opt);
    case 10:
      return run_tone_out<Px, Precision, 10>(frames, lut, regs, opt);
    case 11:
      return run_tone_out<Px, Precision, 11>(frames, lut, regs, opt);
    case 12:
      return run_tone_out<Px, Precision, 12>(frames, lut, regs, opt);
    default:
      throw Error("tone block: output bits " + std::to_string(opt.tone.out_bits) + " not in 8..12",
                  Error::kUsage);
  }
}

template <class Precision>
RtlRunResult run_preset(const std::vector<cv::Mat>& frames, PixelKind kind, const QuantizedLut& lut,
                        const CoreRegisters& regs, const RtlRunOptions& opt) {
  switch (kind) {
    case PixelKind::kMono8:
      return run_chain<PixelMono8, Precision>(frames, lut, regs, opt);
    case PixelKind::kRgb8:
      return run_chain<PixelRgb8, Precision>(frames, lut, regs, opt);
    case PixelKind::kMono10:
      return run_chain<PixelMono10, Precision>(frames, lut, regs, opt);
    case PixelKind::kMono12:
      return run_chain<PixelMono12, Precision>(frames, lut, regs, opt);
  }
  throw Error("unknown pixel format");
}

}  // namespace

GeneratorConfig generator_config_of(const LoadedCore& core) {
  GeneratorConfig g;
  if (core.mode == CoordMode::kLut) return g;
  const LutFormatInfo want = lut_format(core.lut.format.preset);
  const GenFormat& f = core.gen_format;
  if (f.coef_frac_bits != default_coef_frac_bits(core.mode) ||
      f.coord_frac_bits != want.frac_bits || f.weight_bits != want.weight_bits) {
    g.note = "the cycle model's " + coord_mode_name(core.mode) +
             " generator is built for the default formats; this core's generated LUT is "
             "streamed on s_axis_lut";
    return g;
  }
  CoreRegisterValues cv;
  cv.in_width = core.src_width;
  cv.in_height = core.src_height;
  cv.out_width = core.lut.width;
  cv.out_height = core.lut.height;
  const RegisterMap map = generator_register_map(core.mode, f, cv, &core.radial, &core.mesh);
  const std::vector<std::uint64_t> words = regmap_words(map);
  for (std::size_t k = static_cast<std::size_t>(kCoreFieldCount); k < words.size(); ++k)
    g.fields.push_back(static_cast<std::uint32_t>(words[k]));
  switch (core.mode) {
    case CoordMode::kPoly:
      g.source = CoordSource::kPoly;
      break;
    case CoordMode::kRadial: {
      g.source = CoordSource::kRadial;
      constexpr int kBits = hw::RadialTableFormatDefault::kEntryBits;
      for (const std::int64_t e : core.radial.table)
        g.table.push_back(static_cast<std::uint32_t>(static_cast<std::uint64_t>(e) &
                                                     ((std::uint64_t{1} << kBits) - 1u)));
      break;
    }
    case CoordMode::kMesh:
      g.source = CoordSource::kMesh;
      g.mesh = mesh_node_words(core.mesh, mesh_widths(f.coef_frac_bits));
      break;
    case CoordMode::kLut:
      break;
  }
  return g;
}

std::uint32_t border_word(PixelKind kind, std::uint32_t sample) {
  switch (kind) {
    case PixelKind::kMono8:
      return PixelPack<PixelMono8>::splat(sample);
    case PixelKind::kRgb8:
      return PixelPack<PixelRgb8>::splat(sample);
    case PixelKind::kMono10:
      return PixelPack<PixelMono10>::splat(sample);
    case PixelKind::kMono12:
      return PixelPack<PixelMono12>::splat(sample);
  }
  return 0;
}

RtlRunResult run_rtl(const std::vector<cv::Mat>& frames, PixelKind kind, const QuantizedLut& lut,
                     const CoreRegisters& regs, const RtlRunOptions& options) {
  if (frames.empty()) throw Error("no frames to run", Error::kUsage);
  for (const cv::Mat& f : frames) {
    check_image(f, kind);
    if (f.size() != frames[0].size())
      throw Error("all frames of a run must have the same size", Error::kInput);
  }
  const VideoTiming& t = options.timing;
  if (!t.back_to_back() && (t.width != frames[0].cols || t.height != frames[0].rows))
    throw Error("timing " + t.name + " has an active area of " + std::to_string(t.width) + "x" +
                    std::to_string(t.height) + " but the frames are " +
                    std::to_string(frames[0].cols) + "x" + std::to_string(frames[0].rows),
                Error::kUsage);
  const LutFormatInfo want = lut_format(lut.format.preset);
  if (lut.format.frac_bits != want.frac_bits || lut.format.weight_bits != want.weight_bits)
    throw Error("the cycle model is built for the default and opencv presets; this LUT has F = " +
                    std::to_string(lut.format.frac_bits) +
                    ", B = " + std::to_string(lut.format.weight_bits),
                Error::kUsage);
  if (lut.width < 1 || lut.height < 1 ||
      lut.size() != static_cast<std::size_t>(lut.width) * static_cast<std::size_t>(lut.height))
    throw Error("LUT size does not match its " + std::to_string(lut.width) + "x" +
                    std::to_string(lut.height) + " output",
                Error::kInput);
  if (lut.format.preset == Preset::kOpenCV)
    return run_preset<hw::PrecisionOpenCV>(frames, kind, lut, regs, options);
  return run_preset<hw::PrecisionDefault>(frames, kind, lut, regs, options);
}

}  // namespace rtl

namespace {
HlsRun to_hls_run(const rtl::RtlRunResult& r, PixelKind kind, const QuantizedLut& lut) {
  if (!r.finished) throw Error("the cycle model did not finish the frame (internal error)");
  HlsRun run;
  run.status = r.status;
  run.status.flags = r.flags & rtl::kHlsStatusBits;
  run.status.cycles = r.cycles;
  run.lut_words_left = r.lut_words_left;
  run.video_beats_left = r.video_beats_left;
  if (!r.frames.empty()) {
    run.image = r.frames.front();
  } else {
    run.image = cv::Mat(lut.height, lut.width, rtl::image_type_of(kind), cv::Scalar::all(0));
  }
  return run;
}
}  // namespace

HlsRun run_rtl_model(const cv::Mat& src, PixelKind kind, const QuantizedLut& lut,
                     const CoreRegisters& regs) {
  return to_hls_run(rtl::run_rtl({src}, kind, lut, regs), kind, lut);
}

HlsRun run_rtl_model(const cv::Mat& src, PixelKind kind, const LoadedCore& core) {
  rtl::RtlRunOptions opt;
  opt.generator = rtl::generator_config_of(core);
  return to_hls_run(rtl::run_rtl({src}, kind, core.lut, core.regs, opt), kind, core.lut);
}

PipelineRun run_rtl_pipeline(const cv::Mat& src, PixelKind kind, const LoadedCore& core) {
  PipelineRun pr;
  if (!core.tone) {
    pr.core = run_rtl_model(src, kind, core);
    return pr;
  }
  rtl::RtlRunOptions opt;
  opt.generator = rtl::generator_config_of(core);
  opt.tone.out_bits = core.tone->out_bits;
  opt.tone.tables = {core.tone->table};
  opt.tone.bypass = core.tone_bypass;
  const rtl::RtlRunResult r = rtl::run_rtl({src}, kind, core.lut, core.regs, opt);
  pr.core = to_hls_run(r, kind, core.lut);
  if (r.tone_frames.empty() || r.tone_stats.empty())
    throw Error("the cycle model's tone block did not finish the frame (internal error)");
  ToneRun t;
  t.image = r.tone_frames.front();
  t.stats = r.tone_stats.front();
  t.flags = r.tone_flags;
  pr.tone = t;
  return pr;
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Host driver of the HLS core: image <-> AXI4-Stream beats, LUT -> LUT stream, status readback.
#include "host/sim/hls_model.h"

#include <algorithm>
#include <memory>
#include <type_traits>

#include "hls/ldc_core.h"
#include "hls_stream.h"
#include "host/sim/heap_line_buffer.h"
#include "host/sim/video_beat.h"
#include "host/util/error.h"

namespace ldc {

PixelKind pixel_kind_from_name(const std::string& name) {
  return enum_from_name(kPixelKindNames, name, "pixel format");
}

std::string pixel_kind_name(PixelKind k) {
  return enum_name(kPixelKindNames, k);
}

int pixel_bits(PixelKind k) {
  return k == PixelKind::kMono10 ? 10 : k == PixelKind::kMono12 ? 12 : 8;
}
int pixel_channels(PixelKind k) {
  return k == PixelKind::kRgb8 ? 3 : 1;
}

PixelKind pixel_kind_for_image(const cv::Mat& img) {
  if (img.type() == CV_8UC1) return PixelKind::kMono8;
  if (img.type() == CV_8UC3) return PixelKind::kRgb8;
  if (img.type() == CV_16UC1) return PixelKind::kMono12;
  throw Error("unsupported image type (channels " + std::to_string(img.channels()) + ", depth " +
                  std::to_string(img.depth()) + "): the core takes 8-bit mono/RGB or 16-bit mono",
              Error::kInput);
}

std::string status_flag_names(std::uint32_t flags) {
  static const char* const kNames[] = {"schedule_violation", "outside",        "partial_border",
                                       "sof_missing",        "sof_unexpected", "eol_early",
                                       "eol_missing",        "config_error"};
  std::string s;
  for (unsigned b = 0; b < 8; ++b)
    if (flags & (1u << b)) s += (s.empty() ? "" : "|") + std::string(kNames[b]);
  return s.empty() ? "none" : s;
}

namespace {

template <class Px>
typename Px::Tdata source_tdata(const cv::Mat& src, int u, int v) {
  const int max_sample = static_cast<int>(Px::kMaxSample);
  typename Px::Tdata d = 0;
  for (int c = 0; c < Px::kChannels; ++c) {
    int s;
    if (Px::kChannels == 3) {
      // OpenCV BGR -> UG934 order: channel 0 = G, 1 = B, 2 = R.
      static const int kFromBgr[3] = {1, 0, 2};
      s = src.at<cv::Vec3b>(v, u)[kFromBgr[c]];
    } else if (src.depth() == CV_16U) {
      s = src.at<std::uint16_t>(v, u);
    } else {
      s = src.at<std::uint8_t>(v, u);
    }
    if (s > max_sample)
      throw Error("sample value " + std::to_string(s) + " at (" + std::to_string(u) + ", " +
                      std::to_string(v) + ") exceeds the " + std::to_string(Px::kBits) +
                      "-bit pixel format",
                  Error::kInput);
    d.range(c * Px::kPadBits + Px::kBits - 1, c * Px::kPadBits) = static_cast<unsigned>(s);
  }
  return d;
}

template <class Core>
void push_source_row(const cv::Mat& src, int v, hls::stream<typename Core::Beat>& s) {
  using Px = typename Core::Px;
  for (int u = 0; u < src.cols; ++u)
    s.write(video_beat<typename Core::Beat>(source_tdata<Px>(src, u, v), u, v, src.cols));
}

/// The LUT row as the core's words: each raw coordinate in Core's Q{I}.{F} field (a LUT of
/// fewer integer bits is sign-extended, which keeps every value).
template <class Core>
void push_lut_row(const QuantizedLut& lut, int v, hls::stream<typename Core::LutWord>& s) {
  const int b = Core::Fmt::kCoordBits;
  const std::uint64_t mask = (std::uint64_t{1} << b) - 1;
  const std::size_t base = static_cast<std::size_t>(v) * static_cast<std::size_t>(lut.width);
  for (int u = 0; u < lut.width; ++u) {
    const std::size_t i = base + static_cast<std::size_t>(u);
    s.write(typename Core::LutWord((static_cast<std::uint64_t>(lut.x[i]) & mask) |
                                   ((static_cast<std::uint64_t>(lut.y[i]) & mask) << b)));
  }
}

template <class Px>
void store_output(const typename Px::Word& px, cv::Mat& image, int u, int v) {
  for (int c = 0; c < Px::kChannels; ++c) {
    const unsigned s =
        static_cast<unsigned>(px.range(c * Px::kBits + Px::kBits - 1, c * Px::kBits).to_uint64());
    if (Px::kChannels == 3) {
      static const int kToBgr[3] = {1, 0, 2};
      image.at<cv::Vec3b>(v, u)[kToBgr[c]] = static_cast<std::uint8_t>(s);
    } else if (Px::kBits > 8) {
      image.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(s);
    } else {
      image.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(s);
    }
  }
}

template <class Core>
typename Core::Config make_config(const cv::Mat& src, const QuantizedLut& lut,
                                  const CoreRegisters& regs) {
  using Px = typename Core::Px;
  typename Core::Config cfg;
  cfg.in_width = src.cols;
  cfg.in_height = src.rows;
  cfg.out_width = lut.width;
  cfg.out_height = lut.height;
  cfg.line_rows = regs.line_rows;
  cfg.latency_rows = regs.latency_rows;
  typename Px::Word border = 0;
  for (int c = 0; c < Px::kChannels; ++c)
    border.range(c * Px::kBits + Px::kBits - 1, c * Px::kBits) = regs.border;
  cfg.border = border;
  return cfg;
}

CoreStatusHost to_host(const CoreStatus& st) {
  CoreStatusHost h;
  h.flags = static_cast<std::uint32_t>(st.flags.to_uint64());
  h.schedule_violations = st.schedule_violations.to_uint64();
  h.outside_pixels = st.outside_pixels.to_uint64();
  h.partial_pixels = st.partial_pixels.to_uint64();
  h.stream_errors = st.stream_errors.to_uint64();
  h.in_pixels = st.in_pixels.to_uint64();
  h.out_pixels = st.out_pixels.to_uint64();
  h.cycles = st.cycles.to_uint64();
  return h;
}

/// The row-period driver's own line buffer (run_frame declares its own): megabytes, so on the
/// heap, never on the stack. LineBuffer's array at the compiled capacity; HeapLineBuffer's
/// storage, sized for the frame's N and W_in, at the host capacity.
template <class Core, bool kArray = std::is_array<typename Core::LineMem>::value>
struct LineStore {
  typename Core::LineMem mem;
  explicit LineStore(const typename Core::FrameState&) {}
};
template <class Core>
struct LineStore<Core, false> {
  typename Core::LineMem mem;
  explicit LineStore(const typename Core::FrameState& st) : mem(st.rows, st.in_w) {}
};

/// begin_frame, T x C clock(), end_frame: run_frame's body on the driver's own line buffer,
/// calling `period` before each row period (to refill the streams) and `drain` after it.
template <class Core, class Period, class Drain>
CoreStatus clock_frame(const typename Core::Config& cfg, hls::stream<typename Core::Beat>& s_video,
                       hls::stream<typename Core::LutWord>& s_lut,
                       hls::stream<typename Core::Beat>& m_video, Period period, Drain drain) {
  CoreStatus status;
  typename Core::FrameState st;
  if (Core::begin_frame(cfg, st)) {
    const auto store = std::make_unique<LineStore<Core>>(st);
    for (int t = 0; t < st.period_rows; ++t) {
      period(t, st.lat);
      for (int c = 0; c < st.period_cols; ++c) Core::clock(st, store->mem, s_video, s_lut, m_video);
      drain();
    }
  }
  Core::end_frame(st, status);
  return status;
}

/// Drives the core one row period at a time: each stream holds at most one row, so a 1080p
/// frame stays in cache. Executes exactly the clocks run_frame executes (begin_frame, T x C
/// clock(), end_frame); a test checks the two drivers agree pixel for pixel. The whole-frame
/// driver calls run_frame itself at the compiled capacity; a heap-buffer core has no static
/// buffer, so there it fills the streams with the whole frame and runs run_frame's body
/// (clock_frame) once.
template <class Core>
HlsRun run_typed(const cv::Mat& src, const QuantizedLut& lut, const CoreRegisters& regs,
                 bool whole_frame) {
  using Px = typename Core::Px;
  constexpr bool kArrayBuffer = std::is_array<typename Core::LineMem>::value;
  const int type = Px::kChannels == 3 ? CV_8UC3 : (Px::kBits > 8 ? CV_16UC1 : CV_8UC1);
  HlsRun run;
  run.image = cv::Mat(lut.height, lut.width, type, cv::Scalar::all(0));
  hls::stream<typename Core::Beat> s_video("s_video");
  hls::stream<typename Core::LutWord> s_lut("s_lut");
  hls::stream<typename Core::Beat> m_video("m_video");
  const typename Core::Config cfg = make_config<Core>(src, lut, regs);
  CoreStatus status;
  std::size_t produced = 0;
  const std::size_t out_total =
      static_cast<std::size_t>(lut.width) * static_cast<std::size_t>(lut.height);
  auto drain = [&]() {
    while (!m_video.empty()) {
      const typename Core::Beat b = m_video.read();
      if (produced < out_total)
        store_output<Px>(Core::unpack(b.data), run.image,
                         static_cast<int>(produced % static_cast<std::size_t>(lut.width)),
                         static_cast<int>(produced / static_cast<std::size_t>(lut.width)));
      ++produced;
    }
  };
  if (whole_frame) {
    for (int v = 0; v < src.rows; ++v) push_source_row<Core>(src, v, s_video);
    for (int v = 0; v < lut.height; ++v) push_lut_row<Core>(lut, v, s_lut);
    if constexpr (kArrayBuffer) {
      Core::run_frame(s_video, s_lut, m_video, cfg, status);
    } else {
      status = clock_frame<Core>(
          cfg, s_video, s_lut, m_video, [](int, int) {}, [] {});
    }
    drain();
  } else {
    status = clock_frame<Core>(
        cfg, s_video, s_lut, m_video,
        [&](int t, int lat) {
          if (t < src.rows) push_source_row<Core>(src, t, s_video);
          const int y = t - lat;
          if (y >= 0 && y < lut.height) push_lut_row<Core>(lut, y, s_lut);
        },
        drain);
  }
  run.status = to_host(status);
  run.lut_words_left = s_lut.size();
  run.video_beats_left = s_video.size();
  if (produced != (run.status.flags & hw::kStatusConfigError ? 0 : out_total))
    throw Error("internal: the core produced " + std::to_string(produced) + " pixels, expected " +
                    std::to_string(out_total),
                Error::kHardware);
  return run;
}

/// LutCore at the compiled capacity (the synthesized core) or at the host capacity.
template <class Px, class Precision, bool kHost>
struct CoreOf {
  using type = LutCore<Px, Precision>;
};
template <class Px, class Precision>
struct CoreOf<Px, Precision, true> {
  using type =
      LutCore<Px, hw::PrecisionWithIntBits<Precision, kHostLutIntBits>, kHostMaxDim, kHostMaxDim,
              kHostMaxDim, HeapLineBuffer<typename Px::Word, kHostMaxDim, kHostMaxDim>>;
};

template <class Precision, bool kHost>
HlsRun run_preset(const cv::Mat& src, PixelKind kind, const QuantizedLut& lut,
                  const CoreRegisters& regs, bool whole) {
  switch (kind) {
    case PixelKind::kMono8:
      return run_typed<typename CoreOf<PixelMono8, Precision, kHost>::type>(src, lut, regs, whole);
    case PixelKind::kRgb8:
      return run_typed<typename CoreOf<PixelRgb8, Precision, kHost>::type>(src, lut, regs, whole);
    case PixelKind::kMono10:
      return run_typed<typename CoreOf<PixelMono10, Precision, kHost>::type>(src, lut, regs, whole);
    case PixelKind::kMono12:
      return run_typed<typename CoreOf<PixelMono12, Precision, kHost>::type>(src, lut, regs, whole);
  }
  throw Error("unknown pixel format");
}

template <bool kHost>
HlsRun run_capacity(const cv::Mat& src, PixelKind kind, const QuantizedLut& lut,
                    const CoreRegisters& regs, bool whole) {
  if (lut.format.preset == Preset::kOpenCV)
    return run_preset<hw::PrecisionOpenCV, kHost>(src, kind, lut, regs, whole);
  return run_preset<hw::PrecisionDefault, kHost>(src, kind, lut, regs, whole);
}

}  // namespace

void check_core_image(const cv::Mat& src, PixelKind kind) {
  const int want_type = kind == PixelKind::kRgb8    ? CV_8UC3
                        : kind == PixelKind::kMono8 ? CV_8UC1
                                                    : CV_16UC1;
  if (src.type() != want_type)
    throw Error("image type does not match pixel format " + pixel_kind_name(kind) +
                    (want_type == CV_16UC1  ? " (needs a 16-bit single-channel image)"
                     : want_type == CV_8UC3 ? " (needs an 8-bit 3-channel image)"
                                            : " (needs an 8-bit single-channel image)"),
                Error::kInput);
  if (src.cols < 2 || src.rows < 2) throw Error("image smaller than 2x2", Error::kInput);
}

bool fits_compiled_core(int src_width, int src_height, const QuantizedLut& lut,
                        const CoreRegisters& regs) {
  return std::max(src_width, lut.width) <= hw::kMaxWidth &&
         std::max({src_height, lut.height, regs.latency_rows}) <= hw::kMaxHeight &&
         regs.line_rows <= hw::kMaxLineRows && lut.format.int_bits <= hw::kLutCoordIntBits;
}

HlsRun run_hls_model(const cv::Mat& src, PixelKind kind, const QuantizedLut& lut,
                     const CoreRegisters& regs, HlsDriver driver, HlsCapacity capacity) {
  const bool whole = driver == HlsDriver::kWholeFrame;
  check_core_image(src, kind);
  if (lut.format.int_bits > kHostLutIntBits)
    throw Error("LUT coordinates Q" + std::to_string(lut.format.int_bits) + " exceed the Q" +
                    std::to_string(kHostLutIntBits) + " of the host models",
                Error::kInput);
  if (capacity == HlsCapacity::kHost && !fits_compiled_core(src.cols, src.rows, lut, regs))
    return run_capacity<true>(src, kind, lut, regs, whole);
  if (lut.format.int_bits > hw::kLutCoordIntBits)
    throw Error("the LUT has Q" + std::to_string(lut.format.int_bits) +
                    " coordinates (frames beyond " + std::to_string(hw::kMaxWidth) +
                    "); the compiled core takes Q" + std::to_string(hw::kLutCoordIntBits) +
                    ": run it at the host capacity",
                Error::kCapacity);
  return run_capacity<false>(src, kind, lut, regs, whole);
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// LutCore at swept (F, B): image <-> AXI4-Stream beats, LUT stream, status readback (mono8).
#include "host/sim/precision_core.h"

#include <array>
#include <cmath>
#include <utility>

#include "hls/ldc_core.h"
#include "hls_stream.h"
#include "host/hw/coord_modes.h"
#include "host/sim/video_beat.h"
#include "host/util/error.h"

namespace ldc {

namespace {

constexpr int kDefaultF = 11;
using Fn = HlsRun (*)(const cv::Mat&, const QuantizedLut&, const CoreRegisters&);

template <int kF, int kB>
HlsRun run_core(const cv::Mat& src, const QuantizedLut& lut, const CoreRegisters& regs) {
  using Core = LutCore<PixelMono8, hw::PrecisionCustom<kF, kB>>;
  using Beat = typename Core::Beat;
  const int w = src.cols, h = src.rows;
  hls::stream<Beat> s_video("s_video");
  hls::stream<typename Core::LutWord> s_lut("s_lut");
  hls::stream<Beat> m_video("m_video");
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      s_video.write(video_beat<Beat>(src.at<std::uint8_t>(v, u), u, v, w));
  for (const std::uint64_t word : lut_words(lut)) s_lut.write(typename Core::LutWord(word));
  CoreConfig<PixelMono8> cfg;
  cfg.in_width = w;
  cfg.in_height = h;
  cfg.out_width = lut.width;
  cfg.out_height = lut.height;
  cfg.line_rows = regs.line_rows;
  cfg.latency_rows = regs.latency_rows;
  cfg.border = regs.border;
  CoreStatus st;
  Core::run_frame(s_video, s_lut, m_video, cfg, st);
  HlsRun run;
  run.status.flags = static_cast<std::uint32_t>(st.flags.to_uint64());
  run.status.schedule_violations = st.schedule_violations.to_uint64();
  run.status.outside_pixels = st.outside_pixels.to_uint64();
  run.status.partial_pixels = st.partial_pixels.to_uint64();
  run.status.stream_errors = st.stream_errors.to_uint64();
  run.status.in_pixels = st.in_pixels.to_uint64();
  run.status.out_pixels = st.out_pixels.to_uint64();
  run.status.cycles = st.cycles.to_uint64();
  run.lut_words_left = s_lut.size();
  run.video_beats_left = s_video.size();
  run.image = cv::Mat(lut.height, lut.width, CV_8UC1, cv::Scalar::all(0));
  const std::size_t produced = m_video.size();
  for (std::size_t k = 0; k < produced; ++k) {
    const Beat b = m_video.read();
    const std::size_t v = k / static_cast<std::size_t>(lut.width);
    if (v >= static_cast<std::size_t>(lut.height)) break;
    run.image.at<std::uint8_t>(static_cast<int>(v),
                               static_cast<int>(k % static_cast<std::size_t>(lut.width))) =
        static_cast<std::uint8_t>(b.data.to_uint64());
  }
  return run;
}

template <int kF>
struct ByFrac {
  static HlsRun run(const cv::Mat& s, const QuantizedLut& l, const CoreRegisters& r) {
    return run_core<kF, kF>(s, l, r);
  }
};
template <int kB>
struct ByWeight {
  static HlsRun run(const cv::Mat& s, const QuantizedLut& l, const CoreRegisters& r) {
    return run_core<kDefaultF, kB>(s, l, r);
  }
};

template <template <int> class Entry, int kLo, int... kIs>
constexpr std::array<Fn, sizeof...(kIs)> table(std::integer_sequence<int, kIs...>) {
  return {{&Entry<kLo + kIs>::run...}};
}

constexpr auto kByFrac = table<ByFrac, kMinCoordFrac>(
    std::make_integer_sequence<int, kMaxCoordFrac - kMinCoordFrac + 1>{});
constexpr auto kByWeight = table<ByWeight, kMinCoordFrac>(
    std::make_integer_sequence<int, kDefaultF - kMinCoordFrac + 1>{});

std::int64_t floor_shift(std::int64_t raw, int f) {
  return raw >= 0 ? (raw >> f) : -((-raw + (std::int64_t{1} << f) - 1) >> f);
}

}  // namespace

bool precision_core_compiled(int f, int b) {
  return (b == f && f >= kMinCoordFrac && f <= kMaxCoordFrac) ||
         (f == kDefaultF && b >= kMinCoordFrac && b <= kDefaultF);
}

void check_precision_core_compiled(int f, int b) {
  if (!precision_core_compiled(f, b))
    throw Error("pixel datapath with F = " + std::to_string(f) + ", B = " + std::to_string(b) +
                    " is not compiled: the dispatch table holds F = " +
                    std::to_string(kMinCoordFrac) + ".." + std::to_string(kMaxCoordFrac) +
                    " with B = F, and B = " + std::to_string(kMinCoordFrac) + ".." +
                    std::to_string(kDefaultF) + " at F = " + std::to_string(kDefaultF) +
                    " (host/sim/precision_core.cpp)",
                Error::kUsage);
}

HlsRun run_precision_core(const cv::Mat& src, const QuantizedLut& lut, const CoreRegisters& regs) {
  const int f = lut.format.frac_bits, b = lut.format.weight_bits;
  check_precision_core_compiled(f, b);
  if (src.type() != CV_8UC1 || src.cols < 2 || src.rows < 2)
    throw Error("precision sweeps run 8-bit mono frames of at least 2x2", Error::kInput);
  if (b == f) return kByFrac[static_cast<std::size_t>(f - kMinCoordFrac)](src, lut, regs);
  return kByWeight[static_cast<std::size_t>(b - kMinCoordFrac)](src, lut, regs);
}

QuantizedLut quantize_map_bits(const DenseMap& map, int f, int b, int src_w, int src_h) {
  QuantizedLut lut;
  lut.width = map.width;
  lut.height = map.height;
  lut.format = lut_format_bits(f, b);
  const double scale = std::ldexp(1.0, f);
  const std::int64_t max_raw = (std::int64_t{1} << (lut.format.coord_bits - 1)) - 1;
  const std::int64_t min_raw = lut.format.outside_raw;
  lut.x.resize(map.x.size());
  lut.y.resize(map.y.size());
  for (std::size_t i = 0; i < map.x.size(); ++i) {
    std::int64_t rx = min_raw, ry = min_raw;
    bool ok = map.valid(i);
    if (ok) {
      const double qx = map.x[i] * scale, qy = map.y[i] * scale;
      ok = std::fabs(qx) < 1e15 && std::fabs(qy) < 1e15;
      if (ok) {
        rx = static_cast<std::int64_t>(std::floor(qx + 0.5));
        ry = static_cast<std::int64_t>(std::floor(qy + 0.5));
        const std::int64_t x0 = floor_shift(rx, f), y0 = floor_shift(ry, f);
        ok = x0 >= -1 && x0 < src_w && y0 >= -1 && y0 < src_h && rx <= max_raw && ry <= max_raw &&
             rx > min_raw && ry > min_raw;
      }
    }
    lut.x[i] = ok ? rx : min_raw;
    lut.y[i] = ok ? ry : min_raw;
  }
  return lut;
}

}  // namespace ldc

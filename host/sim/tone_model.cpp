// SPDX-License-Identifier: Apache-2.0
// HLS tone stage C-simulation driver.
#include "host/sim/tone_model.h"

#include <string>

#include "hls/ldc_tone.h"
#include "host/hw/lut.h"
#include "host/sim/video_beat.h"
#include "host/util/error.h"

namespace ldc {

struct HlsToneModel::Impl {
  virtual ~Impl() = default;
  virtual int tables() const = 0;
  virtual void write_table(int t, const std::vector<std::uint16_t>& entries) = 0;
  virtual void commit() = 0;
  virtual ToneRun run_frame(const cv::Mat& corrected, bool bypass, bool tap_input,
                            const cv::Mat& input) = 0;
};

namespace {

template <class Px>
typename Px::Tdata tdata_of(const cv::Mat& img, int u, int v) {
  typename Px::Tdata d = 0;
  for (int c = 0; c < Px::kChannels; ++c) {
    int s;
    if (Px::kChannels == 3) {
      static const int kFromBgr[3] = {1, 0, 2};  // UG934 order: G, B, R
      s = img.at<cv::Vec3b>(v, u)[kFromBgr[c]];
    } else if (img.depth() == CV_16U) {
      s = img.at<std::uint16_t>(v, u);
    } else {
      s = img.at<std::uint8_t>(v, u);
    }
    if (s > static_cast<int>(Px::kMaxSample))
      throw Error("tone stage: sample " + std::to_string(s) + " at (" + std::to_string(u) + ", " +
                  std::to_string(v) + ") exceeds " + std::to_string(Px::kBits) + " bits");
    d.range(c * Px::kPadBits + Px::kBits - 1, c * Px::kPadBits) = s;
  }
  return d;
}

template <class Px>
void check_image(const cv::Mat& img, const char* what) {
  const int want = Px::kChannels == 3 ? CV_8UC3 : (Px::kBits == 8 ? CV_8UC1 : CV_16UC1);
  if (img.empty() || img.type() != want)
    throw Error(std::string("tone stage: the ") + what + " frame does not match the pixel format");
}

template <class Px>
void feed(const cv::Mat& img, hls::stream<VideoBeat<Px>>& s) {
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u)
      s.write(video_beat<VideoBeat<Px>>(tdata_of<Px>(img, u, v), u, v, img.cols));
}

template <class PxIn, int kOut, bool kPerCh, bool kHost>
struct ImplT final : HlsToneModel::Impl {
  static constexpr int kMaxW = kHost ? kHostMaxDim : hw::kMaxWidth;
  static constexpr int kMaxH = kHost ? kHostMaxDim : hw::kMaxHeight;
  using Stage = ToneStage<PxIn, kOut, kPerCh, kMaxW, kMaxH>;
  using PxOut = typename Stage::PxOut;
  std::unique_ptr<Stage> stage = std::make_unique<Stage>();

  int tables() const override { return Stage::kTables; }
  void write_table(int t, const std::vector<std::uint16_t>& entries) override {
    if (t < 0 || t >= Stage::kTables || entries.size() != static_cast<std::size_t>(Stage::kEntries))
      throw Error("tone stage: table " + std::to_string(t) + " needs " +
                  std::to_string(Stage::kEntries) + " entries");
    for (int k = 0; k < Stage::kEntries; ++k) {
      if (entries[static_cast<std::size_t>(k)] >= (1u << kOut))
        throw Error("tone stage: entry " + std::to_string(k) + " exceeds " + std::to_string(kOut) +
                    " bits");
      stage->write_entry(t, k, typename Stage::Entry(entries[static_cast<std::size_t>(k)]));
    }
  }
  void commit() override { stage->commit(); }
  ToneRun run_frame(const cv::Mat& corrected, bool bypass, bool tap_input,
                    const cv::Mat& input) override {
    check_image<PxIn>(corrected, "corrected");
    for (const cv::Mat* m : {&corrected, &input})
      if (m->cols > kMaxW || m->rows > kMaxH)
        throw Error("tone stage: a " + std::to_string(m->cols) + "x" + std::to_string(m->rows) +
                        " frame exceeds the build's " + std::to_string(kMaxW) + "x" +
                        std::to_string(kMaxH) + " (HlsToneModel host_capacity)",
                    Error::kCapacity);
    typename Stage::Config cfg;
    cfg.width = corrected.cols;
    cfg.height = corrected.rows;
    cfg.bypass = bypass ? 1 : 0;
    cfg.stats_tap = tap_input ? kStatsTapInput : kStatsTapCorrected;
    if (tap_input) {
      check_image<PxIn>(input, "input");
      hls::stream<VideoBeat<PxIn>> s_tap;
      feed<PxIn>(input, s_tap);
      stage->stats().run_frame(s_tap, input.cols, input.rows);
    }
    hls::stream<typename Stage::InBeat> s_in;
    hls::stream<typename Stage::OutBeat> s_out;
    feed<PxIn>(corrected, s_in);
    stage->run_frame(s_in, s_out, cfg);
    ToneRun run;
    const int depth = kOut == 8 ? CV_8U : CV_16U;
    run.image.create(corrected.rows, corrected.cols, CV_MAKETYPE(depth, PxIn::kChannels));
    for (int v = 0; v < corrected.rows; ++v)
      for (int u = 0; u < corrected.cols; ++u) {
        const typename Stage::OutBeat b = s_out.read();
        for (int c = 0; c < PxIn::kChannels; ++c) {
          static const int kToBgr[3] = {1, 0, 2};  // channel c of the word -> OpenCV channel
          const int s = b.data.range(c * PxOut::kPadBits + kOut - 1, c * PxOut::kPadBits).to_int();
          const int oc = PxIn::kChannels == 3 ? kToBgr[c] : 0;
          if (depth == CV_8U)
            run.image.ptr<std::uint8_t>(v)[u * PxIn::kChannels + oc] = static_cast<std::uint8_t>(s);
          else
            run.image.ptr<std::uint16_t>(v)[u * PxIn::kChannels + oc] =
                static_cast<std::uint16_t>(s);
        }
      }
    const auto& r = stage->stats().results();
    ToneStatsRegisters& st = run.stats;
    st.histogram.resize(std::size_t{1} << PxIn::kBits);
    for (std::size_t k = 0; k < st.histogram.size(); ++k)
      st.histogram[k] = static_cast<std::uint32_t>(stage->stats().histogram(static_cast<int>(k)));
    st.sum_luma10 = r.sum_luma10.to_uint64();
    st.min_luma10 = r.min_luma10.to_int();
    st.max_luma10 = r.max_luma10.to_int();
    for (int i = 0; i < 3; ++i) {
      st.contrast_sum10[static_cast<std::size_t>(i)] = r.contrast_sum10[i].to_uint64();
      st.block_count[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(r.block_count[i]);
    }
    st.pixels = r.pixels.to_uint64();
    st.frames = r.frames.to_uint64();
    run.flags = static_cast<std::uint32_t>(stage->flags());
    return run;
  }
};

template <class PxIn, bool kPerCh, bool kHost>
std::unique_ptr<HlsToneModel::Impl> make_at(int out_bits) {
  switch (out_bits) {
    case 8:
      return std::make_unique<ImplT<PxIn, 8, kPerCh, kHost>>();
    case 9:
      return std::make_unique<ImplT<PxIn, 9, kPerCh, kHost>>();
    case 10:
      return std::make_unique<ImplT<PxIn, 10, kPerCh, kHost>>();
    case 11:
      return std::make_unique<ImplT<PxIn, 11, kPerCh, kHost>>();
    case 12:
      return std::make_unique<ImplT<PxIn, 12, kPerCh, kHost>>();
    default:
      throw Error("tone stage: output bits " + std::to_string(out_bits) + " not in 8..12",
                  Error::kUsage);
  }
}

template <class PxIn, bool kPerCh>
std::unique_ptr<HlsToneModel::Impl> make_for_out(int out_bits, bool host) {
  return host ? make_at<PxIn, kPerCh, true>(out_bits) : make_at<PxIn, kPerCh, false>(out_bits);
}

}  // namespace

bool HlsToneModel::needs_host_capacity(int width, int height) {
  return width > hw::kMaxWidth || height > hw::kMaxHeight;
}

HlsToneModel::HlsToneModel(PixelKind kind, int out_bits, bool per_channel, bool host) {
  if (per_channel && kind != PixelKind::kRgb8)
    throw Error("tone stage: per-channel tables need an RGB core", Error::kUsage);
  switch (kind) {
    case PixelKind::kMono8:
      impl_ = make_for_out<PixelMono8, false>(out_bits, host);
      break;
    case PixelKind::kRgb8:
      impl_ = per_channel ? make_for_out<PixelRgb8, true>(out_bits, host)
                          : make_for_out<PixelRgb8, false>(out_bits, host);
      break;
    case PixelKind::kMono10:
      impl_ = make_for_out<PixelMono10, false>(out_bits, host);
      break;
    case PixelKind::kMono12:
      impl_ = make_for_out<PixelMono12, false>(out_bits, host);
      break;
  }
}
HlsToneModel::~HlsToneModel() = default;
int HlsToneModel::tables() const {
  return impl_->tables();
}
void HlsToneModel::write_table(int t, const std::vector<std::uint16_t>& entries) {
  impl_->write_table(t, entries);
}
void HlsToneModel::commit() {
  impl_->commit();
}
ToneRun HlsToneModel::run_frame(const cv::Mat& corrected, bool bypass, bool tap_input,
                                const cv::Mat& input) {
  return impl_->run_frame(corrected, bypass, tap_input, input);
}

}  // namespace ldc

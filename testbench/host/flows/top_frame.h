// SPDX-License-Identifier: Apache-2.0
// One mono8 frame into a generator top's s_axis_video (UG934 framing: TUSER = SOF on the first
// beat, TLAST = EOL) and the core registers of a full-frame correction: the stimulus the
// poly, radial and mesh dataflow-top tests share.
#pragma once

#include <opencv2/core.hpp>

#include "hls/ldc_types.h"
#include "host/sim/video_beat.h"

namespace ldc {

template <class Beat, class Stream>
void write_mono8_frame(const cv::Mat& src, Stream& s) {
  for (int v = 0; v < src.rows; ++v)
    for (int u = 0; u < src.cols; ++u)
      s.write(video_beat<Beat>(src.at<std::uint8_t>(v, u), u, v, src.cols));
}

/// Input and output w x h, the plan's rows and latency, border value `border`.
template <class Pixel>
CoreConfig<Pixel> full_frame_config(int w, int h, int line_rows, int latency_rows,
                                    unsigned border) {
  CoreConfig<Pixel> cfg;
  cfg.in_width = w;
  cfg.in_height = h;
  cfg.out_width = w;
  cfg.out_height = h;
  cfg.line_rows = line_rows;
  cfg.latency_rows = latency_rows;
  cfg.border = border;
  return cfg;
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// One beat of an AXI4-Stream video frame as the host-side drivers of the HLS core write it: the
// framing every model run and dataflow-top test shares, in one place.
#pragma once

namespace ldc {

/// The beat of pixel (u, v) of a frame `width` pixels wide carrying `data`: UG934 framing (TUSER
/// = SOF on pixel (0, 0) only, TLAST = EOL on the line's last pixel), every byte valid (TKEEP,
/// TSTRB all ones), TID and TDEST 0.
template <class Beat, class Data>
Beat video_beat(const Data& data, int u, int v, int width) {
  Beat b;
  b.data = data;
  b.keep = -1;
  b.strb = -1;
  b.user = (u == 0 && v == 0) ? 1 : 0;
  b.last = (u == width - 1) ? 1 : 0;
  b.id = 0;
  b.dest = 0;
  return b;
}

}  // namespace ldc

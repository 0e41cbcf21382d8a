// SPDX-License-Identifier: Apache-2.0
// Thin top: interface pragmas around one call of the core (which owns its line buffer).
#include "ldc_top.h"

#include "ldc_pragma.h"

void ldc_top(hls::stream<ldc::TopCore::Beat>& s_video, hls::stream<ldc::TopCore::LutWord>& s_lut,
             hls::stream<ldc::TopCore::Beat>& m_video, const ldc::CoreConfig<ldc::TopPixel>& cfg,
             ldc::CoreStatus& status) {
  LDC_PRAGMA(HLS interface mode = axis port = s_video)
  LDC_PRAGMA(HLS interface mode = axis port = s_lut)
  LDC_PRAGMA(HLS interface mode = axis port = m_video)
  LDC_PRAGMA(HLS interface mode = s_axilite port = cfg bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = status bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = return bundle = ctrl)
  ldc::TopCore::run_frame(s_video, s_lut, m_video, cfg, status);
}

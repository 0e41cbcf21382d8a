// SPDX-License-Identifier: Apache-2.0
// Thin top of --mode poly: polynomial generator -> LUT FIFO -> core, one dataflow region.
#include "ldc_pragma.h"
#include "ldc_top_modes.h"

void ldc_top_poly(hls::stream<ldc::TopCore::Beat>& s_video,
                  hls::stream<ldc::TopCore::Beat>& m_video, const ldc::TopPolyGen::Regs gen,
                  const ldc::CoreConfig<ldc::TopPixel> cfg, ldc::CoreStatus& status) {
  LDC_PRAGMA(HLS interface mode = axis port = s_video)
  LDC_PRAGMA(HLS interface mode = axis port = m_video)
  LDC_PRAGMA(HLS interface mode = s_axilite port = gen bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = cfg bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = status bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = return bundle = ctrl)
  LDC_PRAGMA(HLS stable variable = gen)
  LDC_PRAGMA(HLS stable variable = cfg)
  LDC_PRAGMA(HLS dataflow)
  hls::stream<ldc::TopCore::LutWord> lut("lut");
  LDC_PRAGMA(HLS stream variable = lut depth = ldc::kTopLutFifoDepth)
  ldc::CoreConfig<ldc::TopPixel> core_cfg;
  ldc::GenSizes sizes;
  bool enable;
  ldc::fork_config(cfg, core_cfg, sizes, enable);
  ldc::TopPolyGen::run(gen, sizes, enable, lut);
  ldc::TopCore::run_frame(s_video, lut, m_video, core_cfg, status);
}

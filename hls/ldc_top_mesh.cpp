// SPDX-License-Identifier: Apache-2.0
// Thin top of --mode mesh: mesh generator -> LUT FIFO -> core, one dataflow region.
#include "ldc_pragma.h"
#include "ldc_top_modes.h"

void ldc_top_mesh(hls::stream<ldc::TopCore::Beat>& s_video,
                  hls::stream<ldc::TopMeshGen::NodeWord>& s_mesh,
                  hls::stream<ldc::TopCore::Beat>& m_video, const ldc::TopMeshGen::Regs& gen,
                  const ldc::CoreConfig<ldc::TopPixel>& cfg, ldc::CoreStatus& status,
                  ap_uint<32>& gen_flags) {
  LDC_PRAGMA(HLS interface mode = axis port = s_video)
  LDC_PRAGMA(HLS interface mode = axis port = s_mesh)
  LDC_PRAGMA(HLS interface mode = axis port = m_video)
  LDC_PRAGMA(HLS interface mode = s_axilite port = gen bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = cfg bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = status bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = gen_flags bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = return bundle = ctrl)
  LDC_PRAGMA(HLS dataflow)
  static ldc::TopCore core;
  static ldc::TopMeshGen generator;
  hls::stream<ldc::TopCore::LutWord> lut("lut");
  LDC_PRAGMA(HLS stream variable = lut depth = ldc::kTopLutFifoDepth)
  const bool ok = generator.frame<ldc::hw::kMaxWidth, ldc::hw::kMaxHeight, ldc::hw::kMaxLineRows>(
      gen, cfg, s_mesh, lut);
  core.run_frame(s_video, lut, m_video, cfg, status);
  gen_flags = ok ? 0u : static_cast<unsigned>(ldc::hw::kStatusConfigError);
}

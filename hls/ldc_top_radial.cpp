// SPDX-License-Identifier: Apache-2.0
// Thin top of --mode radial: radial-table generator -> LUT FIFO -> core, one dataflow region.
#include "ldc_pragma.h"
#include "ldc_top_modes.h"

namespace {

/// Dataflow process: the radial generator. Its table RAMs live in a static object here, inside
/// the process and not in the dataflow region.
void radial_generator(
    const ldc::TopRadialGen::Regs& gen,
    const ldc::TopRadialGen::Entry table[static_cast<unsigned>(ldc::TopRadialGen::kEntries)],
    const ldc::GenSizes& sizes, bool enable, hls::stream<ldc::TopCore::LutWord>& lut) {
  static ldc::TopRadialGen generator;
  generator.run(gen, table, sizes, enable, lut);
}

}  // namespace

void ldc_top_radial(
    hls::stream<ldc::TopCore::Beat>& s_video, hls::stream<ldc::TopCore::Beat>& m_video,
    const ldc::TopRadialGen::Regs gen,
    const ldc::TopRadialGen::Entry table[static_cast<unsigned>(ldc::TopRadialGen::kEntries)],
    const ldc::CoreConfig<ldc::TopPixel> cfg, ldc::CoreStatus& status) {
  LDC_PRAGMA(HLS interface mode = axis port = s_video)
  LDC_PRAGMA(HLS interface mode = axis port = m_video)
  LDC_PRAGMA(HLS interface mode = s_axilite port = gen bundle = ctrl)
  LDC_PRAGMA(HLS interface mode = s_axilite port = table bundle = ctrl)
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
  radial_generator(gen, table, sizes, enable, lut);
  ldc::TopCore::run_frame(s_video, lut, m_video, core_cfg, status);
}

// SPDX-License-Identifier: Apache-2.0
// The bit-accurate pixel datapath (LutCore, mono8) at word lengths other than the two presets,
// for precision sweeps: a compiled dispatch table over (F, B).
#pragma once

#include <opencv2/core.hpp>

#include "host/hw/lut.h"
#include "host/sim/hls_model.h"

namespace ldc {

/// (F, B) pairs compiled: F in [kMinCoordFrac, kMaxCoordFrac] with B = F, and B in
/// [kMinCoordFrac, 11] at F = 11 (host/hw/coord_modes.h bounds).
bool precision_core_compiled(int frac_bits, int weight_bits);
/// ldc::Error(kUsage) naming the compiled set when !precision_core_compiled.
void check_precision_core_compiled(int frac_bits, int weight_bits);

/// Runs an 8-bit mono frame through LutCore<PixelMono8, hw::PrecisionCustom<F, B>> with
/// F = lut.format.frac_bits and B = lut.format.weight_bits. ldc::Error(kUsage) if the pair is not
/// compiled, ldc::Error(kInput) if `src` is not CV_8UC1.
HlsRun run_precision_core(const cv::Mat& src, const QuantizedLut& lut, const CoreRegisters& regs);

/// The full-LUT quantization of host/hw/lut.cpp's default preset (round half up, the same outside
/// rule) at any F, with weight bits B recorded in the format.
QuantizedLut quantize_map_bits(const DenseMap& map, int frac_bits, int weight_bits, int src_w,
                               int src_h);

}  // namespace ldc

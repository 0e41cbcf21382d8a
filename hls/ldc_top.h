// SPDX-License-Identifier: Apache-2.0
// The synthesized top: one concrete binding of the LUT core (the only place with INTERFACE
// pragmas).
#pragma once

#include "hls_stream.h"
#include "ldc_core.h"
#include "ldc_types.h"

namespace ldc {
/// The variant the top synthesizes. Change these two aliases to build another pixel format or
/// preset; every width follows from ldc_config.h.
using TopPixel = PixelMono8;
using TopPrecision = hw::PrecisionDefault;
using TopCore = LutCore<TopPixel, TopPrecision>;
}  // namespace ldc

/// AXI4-Stream video in (s_video) and out (m_video), LUT stream in (s_lut), registers and status
/// on AXI4-Lite. One call processes one frame. II = 1 per pixel; see ldc_core.h for the schedule.
void ldc_top(hls::stream<ldc::TopCore::Beat>& s_video, hls::stream<ldc::TopCore::LutWord>& s_lut,
             hls::stream<ldc::TopCore::Beat>& m_video, const ldc::CoreConfig<ldc::TopPixel>& cfg,
             ldc::CoreStatus& status);

// SPDX-License-Identifier: Apache-2.0
// `ldc simulate` as a library: core.json + video timing -> cycle-model run -> timing report.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rtl_model/rtl_config.h"

namespace ldc {
namespace rtl {

constexpr int kSimulateReportVersion = 1;

struct SimulateOptions {
  std::string config;              ///< core.json
  std::string timing = "1080p60";  ///< parse_timing spec; its active size must be the core's input
  int frames = 1;                  ///< frames to stream (>= 1)
  std::string input;               ///< image to stream ("" = a synthetic test pattern per frame)
  std::string out_ready = "always";  ///< parse_ready_pattern spec for m_axis_video TREADY
  std::string vcd;                   ///< VCD trace file ("" = none), written atomically
  std::string report;                ///< JSON report ("" = none), written atomically
  bool check_hls = false;            ///< also run the HLS model on every frame and compare
  std::string model = "rtl";         ///< rtl (cycle model) or verilog (the Verilated RTL)
  RtlParams params;
};

struct SimulateResult {
  nlohmann::json report;
  std::string summary;          ///< a few lines for the terminal
  bool hardware_error = false;  ///< status bits beyond outside/partial_border/input_stalled
  bool hls_mismatch = false;    ///< check_hls found differing samples
  std::string status_names;
};

/// Loads the core, streams the frames with the timing through the cycle model and measures.
/// ldc::Error: kUsage for a bad timing/pattern or a timing whose active area is not the core's
/// input size, kInput for unreadable files, kOutput if a file cannot be written.
SimulateResult simulate(const SimulateOptions& options);

}  // namespace rtl
}  // namespace ldc

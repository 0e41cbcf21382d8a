// SPDX-License-Identifier: Apache-2.0
// Names of the status bits (hw::StatusBit and rtl::RtlStatusBit).
#include "rtl_model/rtl_config.h"

namespace ldc {
namespace rtl {

std::string status_names(std::uint32_t flags) {
  static const char* const kNames[] = {"schedule_violation", "outside",        "partial_border",
                                       "sof_missing",        "sof_unexpected", "eol_early",
                                       "eol_missing",        "config_error",   "lines_missing",
                                       "lines_extra",        "input_stalled",  "mesh_underrun"};
  std::string s;
  for (unsigned b = 0; b < sizeof(kNames) / sizeof(kNames[0]); ++b)
    if (flags & (1u << b)) s += (s.empty() ? "" : "|") + std::string(kNames[b]);
  return s.empty() ? "none" : s;
}

}  // namespace rtl
}  // namespace ldc

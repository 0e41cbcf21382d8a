// SPDX-License-Identifier: Apache-2.0
// Elapsed time for the reports of long-running steps (calibration). Never used in tests.
#pragma once

#include <chrono>

namespace ldc {

using SteadyClock = std::chrono::steady_clock;

/// Milliseconds since t.
inline double ms_since(SteadyClock::time_point t) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - t).count();
}

}  // namespace ldc

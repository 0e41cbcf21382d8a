// SPDX-License-Identifier: Apache-2.0
// Video timing (active area plus blanking) and output-ready patterns for driving the cycle model.
#pragma once

#include <cstdint>
#include <string>

namespace ldc {
namespace rtl {

/// Raster timing of a video source: each line is `width` active pixels (one per clock) then
/// `hblank` idle clocks; each frame is `height` active lines then `vblank` blank lines.
/// width = height = 0 means "back to back": no blanking at all, TVALID always high.
struct VideoTiming {
  std::string name;            ///< "1080p60", or the spec it was parsed from
  int width = 0, height = 0;   ///< active pixels per line, active lines per frame
  int hblank = 0, vblank = 0;  ///< idle clocks per line, blank lines per frame
  double pixel_clock_hz = 0;   ///< the standard's pixel clock (0 if the spec gave none)
  bool back_to_back() const { return width == 0; }
  int line_total() const { return width + hblank; }
  int frame_lines() const { return height + vblank; }
  std::int64_t frame_clocks() const {
    return static_cast<std::int64_t>(line_total()) * frame_lines();
  }
};

/// "1080p60" (1920x1080 in 2200x1125, 148.5 MHz), "1080p30" (same raster, 74.25 MHz), "720p60"
/// (1280x720 in 1650x750, 74.25 MHz), "640x480p60" (640x480 in 800x525, 25.175 MHz), or
/// "WxH+HBLANK+VBLANK" (blanking in clocks per line and lines per frame, no pixel clock).
/// ldc::Error(kUsage) naming the spec otherwise.
VideoTiming parse_timing(const std::string& spec);

/// A source of width x height with no blanking.
VideoTiming back_to_back_timing();

/// TREADY pattern of the output sink.
struct ReadyPattern {
  enum Kind { kAlways, kRandom, kPeriodic };
  Kind kind = kAlways;
  double probability = 1.0;  ///< kRandom: P(TREADY high) per clock
  std::uint32_t seed = 1;    ///< kRandom
  int on = 1, off = 0;       ///< kPeriodic: `on` clocks high, then `off` clocks low, repeating
  int phase = 0;             ///< kPeriodic: clocks into the pattern at reset
  /// Fraction of clocks with TREADY high (for cycle bounds).
  double duty() const;
};

/// "always", "random:P[:SEED]" or "periodic:ON:OFF[:PHASE]"; ldc::Error(kUsage) otherwise.
ReadyPattern parse_ready_pattern(const std::string& spec);
std::string ready_pattern_name(const ReadyPattern& p);

}  // namespace rtl
}  // namespace ldc

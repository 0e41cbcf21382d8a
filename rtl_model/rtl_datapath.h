// SPDX-License-Identifier: Apache-2.0
// The RTL datapath in plain integers: LUT word fields, weights, the two bilinear passes, the
// line-buffer row window and pixel packing.
//
// Written independently of hls/ldc_bilinear.h and hls/ldc_core.h (only the widths come from
// hls/ldc_config.h and hls/ldc_types.h), so "bit-exact with hls/" compares two implementations.
// Q-formats use libcamera's notation: UQ{i}.{f} unsigned, Q{i}.{f} signed two's complement.
#pragma once

#include <cstdint>
#include <type_traits>

#include "hls/ldc_config.h"
#include "host/util/bits.h"

namespace ldc {
namespace rtl {

/// The smallest Verilator port type holding `bits` (CData, SData, IData, QData).
template <int kBits>
struct UintOf {
  static_assert(kBits >= 1 && kBits <= 64, "ports are 1..64 bits");
  using type = typename std::conditional<
      kBits <= 8, std::uint8_t,
      typename std::conditional<
          kBits <= 16, std::uint16_t,
          typename std::conditional<kBits <= 32, std::uint32_t, std::uint64_t>::type>::type>::type;
};

/// Fields of a LUT word of a precision preset (layout in hls/ldc_config.h).
template <class Precision>
struct LutFields {
  using Fmt = hw::LutFormat<Precision>;
  static constexpr int kF = Fmt::kFracBits;    ///< coordinate fraction bits
  static constexpr int kB = Fmt::kWeightBits;  ///< weight fraction bits
  static constexpr int kCoordBits = Fmt::kCoordBits;
  static constexpr std::uint32_t kOne = 1u << kB;  ///< weight 1.0 in UQ1.B

  /// Q{I}.{F} coordinate in bits [kCoordBits-1:0] of v, sign-extended.
  static std::int64_t field(std::uint64_t v) { return sign_extend(v, kCoordBits); }
  static std::int64_t x_raw(std::uint64_t word) { return field(word); }
  static std::int64_t y_raw(std::uint64_t word) { return field(word >> kCoordBits); }

  /// floor(raw / 2^F): the column or row of the window's first tap.
  static std::int64_t floor_pos(std::int64_t raw) {
    return raw >= 0 ? raw / (std::int64_t{1} << kF)
                    : -((-raw + (std::int64_t{1} << kF) - 1) / (std::int64_t{1} << kF));
  }
  /// raw mod 2^F: UQ0.F fraction (two's complement low bits).
  static std::uint32_t frac(std::int64_t raw) {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(raw) &
                                      ((std::uint64_t{1} << kF) - 1));
  }
  /// UQ1.B weight of the second tap: the fraction rounded half up to B bits (identity if B = F).
  static std::uint32_t weight(std::uint32_t f) {
    if constexpr (kB == kF) {
      return f;
    } else {
      return (f + (1u << (kF - kB - 1))) >> (kF - kB);
    }
  }
};

/// Horizontal pass, exact: a * (1 - w) + b * w with samples UQ{P}.0 and w UQ1.B -> UQ{P}.{B}.
template <int kB>
inline std::uint32_t lerp_exact(std::uint32_t a, std::uint32_t b, std::uint32_t w) {
  return a * ((1u << kB) - w) + b * w;
}

/// Vertical pass and the one rounding: (top * (1 - w) + bot * w) is UQ{P}.{2B}, exact; the
/// result is rounded half up to UQ{P}.0. It cannot overflow P bits (the weights sum to 1).
template <int kB>
inline std::uint32_t lerp_round(std::uint32_t top, std::uint32_t bot, std::uint32_t w) {
  const std::uint64_t v = std::uint64_t{top} * ((1u << kB) - w) + std::uint64_t{bot} * w;
  return static_cast<std::uint32_t>((v + (std::uint64_t{1} << (2 * kB - 1))) >> (2 * kB));
}

/// Where a source row stands relative to the row period in which it is read.
enum class RowWindow { kReadable, kNotWritten, kOverwritten };

/// The schedule rule of the core: in row period t a buffer of N rows can serve source row r iff
/// t - N + 1 <= r <= t - 1 (row t is still arriving; rows before t - N + 1 are overwritten).
/// `distance` = t - r, both counted in the same continuous row-period numbering.
inline RowWindow row_window(std::int64_t distance, int line_rows) {
  if (distance < 1) return RowWindow::kNotWritten;
  if (distance > line_rows - 1) return RowWindow::kOverwritten;
  return RowWindow::kReadable;
}

/// Pixel word <-> samples <-> AXI4-Stream TDATA for a hls/ldc_types.h PixelFormat.
template <class Px>
struct PixelPack {
  using Word = typename UintOf<Px::kWordBits>::type;
  using Tdata = typename UintOf<Px::kTdataBits>::type;
  static constexpr std::uint32_t kMask = (1u << Px::kBits) - 1u;

  static std::uint32_t sample(Word w, int c) {
    return static_cast<std::uint32_t>(w >> (c * Px::kBits)) & kMask;
  }
  /// TDATA (sample c at bits [c*pad + bits-1 : c*pad]) -> packed word; padding bits ignored.
  static Word unpack(Tdata d) {
    std::uint32_t w = 0;
    for (int c = 0; c < Px::kChannels; ++c)
      w |= ((static_cast<std::uint32_t>(d) >> (c * Px::kPadBits)) & kMask) << (c * Px::kBits);
    return static_cast<Word>(w);
  }
  /// Packed word -> TDATA, padding bits zero.
  static Tdata pack(Word w) {
    std::uint32_t d = 0;
    for (int c = 0; c < Px::kChannels; ++c) d |= sample(w, c) << (c * Px::kPadBits);
    return static_cast<Tdata>(d);
  }
  /// Every channel = v (the register value of a grey border).
  static Word splat(std::uint32_t v) {
    std::uint32_t w = 0;
    for (int c = 0; c < Px::kChannels; ++c) w |= (v & kMask) << (c * Px::kBits);
    return static_cast<Word>(w);
  }
};

}  // namespace rtl
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Bilinear interpolation of a 2x2 window in fixed point, full precision until one final rounding.
//
// II = 1, latency 2 multiplier stages. Per channel it needs two P x (B+1) multipliers for the
// horizontal pass and two (P+B) x (B+1) for the vertical pass (default preset, 12-bit mono:
// 12x12 and 23x12, each one DSP48 27x18). Nothing is rounded between the passes: the only
// rounding is at the output register, half up, so the result is the correctly rounded bilinear
// value at the quantized coordinate.
#pragma once

#include "ap_int.h"
#include "ldc_config.h"
#include "ldc_pragma.h"

namespace ldc {

namespace detail {
/// Rounds an F-bit fraction to B bits, half up: (f + 2^(F-B-1)) >> (F-B). Specialised for
/// B == F (identity) so no negative shift is ever formed.
template <int F, int B, bool kSame = (F == B)>
struct FracToWeight {
  static ap_uint<B + 1> apply(ap_uint<F> f) {
    const ap_uint<F + 1> wide = ap_uint<F + 1>(f) + ap_uint<F + 1>(1u << (F - B - 1));
    return ap_uint<B + 1>(wide >> (F - B));
  }
};
template <int F, int B>
struct FracToWeight<F, B, true> {
  static ap_uint<B + 1> apply(ap_uint<F> f) { return ap_uint<B + 1>(f); }
};
}  // namespace detail

template <class Px, class Precision>
struct Bilinear {
  static constexpr int kF = Precision::kCoordFracBits;
  static constexpr int kB = Precision::kWeightBits;
  static constexpr int kP = Px::kBits;

  using Sample = typename Px::Sample;
  using Word = typename Px::Word;
  using Frac = ap_uint<kF>;           ///< UQ0.F coordinate fraction
  using Weight = ap_uint<kB + 1>;     ///< UQ1.B, [0, 1]: fraction rounded half up to B bits
  using HSum = ap_uint<kP + kB>;      ///< UQ{P}.{B}: horizontal pass, exact (<= pmax * 2^B)
  using VSum = ap_uint<kP + 2 * kB>;  ///< UQ{P}.{2B}: vertical pass, exact
  static_assert(kP + 2 * kB + 2 <= 64, "accumulators must fit the 64-bit emulation");

  static Weight weight(Frac f) { return detail::FracToWeight<kF, kB>::apply(f); }

  /// One sample: taps p[row][col] of the window, weights ax (columns) and ay (rows).
  /// Output register: (v + 2^(2B-1)) >> 2B, round half up. It cannot overflow: the weights of
  /// each pass sum to exactly 2^B, so v <= pmax * 2^(2B).
  static Sample sample(Sample p00, Sample p01, Sample p10, Sample p11, Weight ax, Weight ay) {
    const Weight one = Weight(1u << kB);
    const Weight bx = Weight(one - ax);
    const Weight by = Weight(one - ay);
    const HSum top = HSum(p00 * bx + p01 * ax);
    const HSum bot = HSum(p10 * bx + p11 * ax);
    const VSum v = VSum(top * by + bot * ay);
    const VSum half = VSum(1ull << (2 * kB - 1));
    return Sample((v + half) >> (2 * kB));
  }

  /// All channels of one pixel (channels share the coordinate and weights).
  static Word pixel(Word w00, Word w01, Word w10, Word w11, Weight ax, Weight ay) {
    Word out = 0;
  channel_loop:
    for (int c = 0; c < Px::kChannels; ++c) {
      LDC_PRAGMA(HLS unroll)
      const int lo = c * kP;
      const int hi = lo + kP - 1;
      const Sample s = sample(Sample(w00.range(hi, lo)), Sample(w01.range(hi, lo)),
                              Sample(w10.range(hi, lo)), Sample(w11.range(hi, lo)), ax, ay);
      out.range(hi, lo) = s;
    }
    return out;
  }
};

}  // namespace ldc

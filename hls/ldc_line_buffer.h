// SPDX-License-Identifier: Apache-2.0
// Circular source-line buffer, banked by (row parity, column parity) for a 2x2 read per clock.
//
// Row r lives in bank row-parity r & 1 at slot (r >> 1) mod H, H = ceil(N / 2), N the runtime
// line-row count; column c lives in bank column-parity c & 1 at word c >> 1. Any 2x2 window
// (y0..y0+1, x0..x0+1) touches each of the four banks exactly once, so with one write port (the
// incoming pixel) and one read port per bank the core sustains II = 1 without port conflicts.
// Cost: 2 * H * ceil(kMaxW / 2) words per row parity, i.e. N (rounded up to even) rows of kMaxW.
//
// The storage is a plain array type (Mem), declared by the function that runs the frame loop
// (LutCore::run_frame) together with its array_partition / bind_storage / dependence pragmas, so
// the pragmas sit in the scope of the declaration (UG1399); these helpers only compute addresses.
#pragma once

#include "ap_int.h"
#include "ldc_config.h"

namespace ldc {

template <class Word, int kMaxW, int kMaxRows>
struct LineBuffer {
  static constexpr int kHalfRows = (kMaxRows + 1) / 2;  ///< slots per row-parity bank
  static constexpr int kHalfCols = (kMaxW + 1) / 2;     ///< words per column-parity bank row
  using Slot = ap_uint<hw::clog2(kHalfRows) + 1>;
  using HalfCol = ap_uint<hw::clog2(kHalfCols) + 1>;
  /// [row parity][column parity][slot][column >> 1]: dims 1 and 2 become four RAM banks.
  using Mem = Word[2][2][static_cast<unsigned>(kHalfRows)][static_cast<unsigned>(kHalfCols)];

  /// Writes pixel `value` of source row `row_parity`/`slot` at column c.
  static void write(Mem& mem, unsigned row_parity, Slot slot, int col, Word value) {
    mem[row_parity & 1u][static_cast<unsigned>(col) & 1u][slot.to_uint()]
       [static_cast<unsigned>(col) >> 1] = value;
  }

  /// Reads bank (rp, cp). Addresses are computed by the caller per bank; out-of-range callers
  /// pass slot 0 / column 0 and discard the value, so the array is never indexed outside.
  static Word read(const Mem& mem, unsigned rp, unsigned cp, Slot slot, HalfCol half_col) {
    return mem[rp][cp][slot.to_uint()][half_col.to_uint()];
  }
};

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Stand-in for the Vitis HLS AXI4-Stream side-channel structs ap_axiu, ap_axis and hls::axis.
// Written against the public ap_int API only, so it also builds on the vendor ap_int.h (the
// -DLDC_VENDOR_HLS_INCLUDE build keeps this header and hls_stream.h; see hls/emu/README.md).
//
// Vitis (2022+) allows side-channel widths of 0 to drop a signal; this emulation requires >= 1
// for user/id/dest (the ldc core always uses ap_axiu<D, 1, 1, 1>).
#ifndef LDC_EMU_AP_AXI_SDATA_H
#define LDC_EMU_AP_AXI_SDATA_H

#include <type_traits>

#include "ap_int.h"

namespace ap_emu_detail {

/// Bit width of an AXI-Stream payload type: T::width for ap types (a public member of every
/// ap_int/ap_uint/ap_fixed/ap_ufixed, emulated or vendor), 8 * sizeof for built-in types.
template <typename T, typename = void>
struct PayloadWidth {
  static constexpr int kValue = static_cast<int>(sizeof(T) * 8);
};
template <typename T>
struct PayloadWidth<T, typename std::enable_if<(sizeof(T::width) > 0)>::type> {
  static constexpr int kValue = T::width;
};

}  // namespace ap_emu_detail

namespace hls {

/// One AXI4-Stream beat carrying a T plus TKEEP, TSTRB, TUSER, TLAST, TID, TDEST.
template <typename T, int U, int TI, int TD>
struct axis {
  static_assert(U >= 1 && TI >= 1 && TD >= 1,
                "hls/emu: AXI-Stream user/id/dest widths must be >= 1 (see hls/emu/README.md)");
  static constexpr int kBytes = (ap_emu_detail::PayloadWidth<T>::kValue + 7) / 8;

  T data;
  ap_uint<kBytes> keep;
  ap_uint<kBytes> strb;
  ap_uint<U> user;
  ap_uint<1> last;
  ap_uint<TI> id;
  ap_uint<TD> dest;
};

}  // namespace hls

/// AXI4-Stream beat with signed data: TDATA ap_int<D>, TKEEP/TSTRB ap_uint<(D+7)/8>, TUSER
/// ap_uint<U>, TLAST ap_uint<1>, TID ap_uint<TI>, TDEST ap_uint<TD>.
template <int D, int U, int TI, int TD>
struct ap_axis {
  static_assert(D >= 1 && U >= 1 && TI >= 1 && TD >= 1,
                "hls/emu: ap_axis widths must be >= 1 (see hls/emu/README.md)");
  ap_int<D> data;
  ap_uint<(D + 7) / 8> keep;
  ap_uint<(D + 7) / 8> strb;
  ap_uint<U> user;
  ap_uint<1> last;
  ap_uint<TI> id;
  ap_uint<TD> dest;
};

/// AXI4-Stream beat with unsigned data (the usual video/pixel stream type).
template <int D, int U, int TI, int TD>
struct ap_axiu {
  static_assert(D >= 1 && U >= 1 && TI >= 1 && TD >= 1,
                "hls/emu: ap_axiu widths must be >= 1 (see hls/emu/README.md)");
  ap_uint<D> data;
  ap_uint<(D + 7) / 8> keep;
  ap_uint<(D + 7) / 8> strb;
  ap_uint<U> user;
  ap_uint<1> last;
  ap_uint<TI> id;
  ap_uint<TD> dest;
};

#endif  // LDC_EMU_AP_AXI_SDATA_H

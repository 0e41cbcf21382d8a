// SPDX-License-Identifier: Apache-2.0
// Bit-accurate, header-only stand-in for the Vitis HLS ap_fixed/ap_ufixed types (widths 1..64).
//
// ap_fixed<W, I, Q, O, N> holds a W-bit two's-complement raw value r meaning r * 2^(I - W); I may
// be larger than W or <= 0. Quantization (Q) and overflow (O) apply only when a value is
// constructed or assigned into a format, exactly like Vitis: arithmetic results are full precision.
// Supported: every Q mode, O in {AP_SAT, AP_SAT_ZERO, AP_SAT_SYM, AP_WRAP}, N = 0.
// See hls/emu/README.md for the differences from the vendor header.
#ifndef LDC_EMU_AP_FIXED_H
#define LDC_EMU_AP_FIXED_H

#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <type_traits>

#include "ap_int.h"

template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
class ap_fixed;
template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
class ap_ufixed;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
class af_range_ref;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
class af_bit_ref;

namespace ap_emu_detail {

__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 UInt128;

/// ap_fixed<W, I, Q, O> or ap_ufixed<W, I, Q, O> (Vitis' _ap_fixed_factory, with modes).
template <int W, int I, bool S, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP>
struct FxFactory {
  using Type = ap_fixed<W, I, Q, O, 0>;
};
template <int W, int I, ap_q_mode Q, ap_o_mode O>
struct FxFactory<W, I, false, Q, O> {
  using Type = ap_ufixed<W, I, Q, O, 0>;
};

/// Rounding decision from the dropped bits: qb is the most significant dropped bit, r the OR of
/// the dropped bits below it, neg the sign of the source, lsb the kept least significant bit.
template <ap_q_mode Q>
constexpr bool round_up(bool neg, bool lsb, bool qb, bool r) {
  return Q == AP_RND           ? qb
         : Q == AP_RND_ZERO    ? (qb && (neg || r))
         : Q == AP_RND_MIN_INF ? (qb && r)
         : Q == AP_RND_INF     ? (qb && (!neg || r))
         : Q == AP_RND_CONV    ? (qb && (lsb || r))
         : Q == AP_TRN_ZERO    ? (neg && (qb || r))
                               : false;
}

/// Overflow handling of an exactly rounded raw value q (Int128, or int64_t when the caller knows
/// q fits): returns the raw bits before wrapping to W.
template <int W, bool S, ap_o_mode O, typename T>
inline std::uint64_t overflow(T q) {
  // Bounds clamped to T's range; with T = int64_t the caller guarantees |q| < 2^62.
  constexpr int kBits = static_cast<int>(sizeof(T) * 8) - 1;
  const T max_raw = S ? (W - 1 >= kBits ? std::numeric_limits<T>::max() : (T{1} << (W - 1)) - 1)
                      : (W >= kBits ? std::numeric_limits<T>::max() : (T{1} << W) - 1);
  const T min_raw = S ? (W - 1 >= kBits ? std::numeric_limits<T>::min() : -(T{1} << (W - 1))) : 0;
  if (O == AP_WRAP) return static_cast<std::uint64_t>(q);
  if (q > max_raw) return O == AP_SAT_ZERO ? 0 : static_cast<std::uint64_t>(max_raw);
  if (q < min_raw) {
    if (O == AP_SAT_ZERO) return 0;
    return static_cast<std::uint64_t>(O == AP_SAT_SYM && S ? min_raw + 1 : min_raw);
  }
  // Vitis AP_SAT_SYM never yields the most negative code, even when it is reached exactly.
  if (O == AP_SAT_SYM && S && q == min_raw) return static_cast<std::uint64_t>(min_raw + 1);
  return static_cast<std::uint64_t>(q);
}

/// Quantizes and overflow-handles the exact value v * 2^-(f_dst + d) into a W-bit raw value of a
/// format with f_dst fractional bits (d > 0 drops d bits, d < 0 appends -d zero bits).
/// |v| < 2^64 on entry. Returns the raw bits before wrapping to W.
template <int W, bool S, ap_q_mode Q, ap_o_mode O>
inline std::uint64_t quantize(Int128 v, int d) {
  Int128 q;
  if (d > 0) {
    const bool neg = v < 0;
    bool qb;
    bool r;
    if (d >= 127) {
      q = neg ? -1 : 0;
      qb = neg;
      r = v != 0;
    } else {
      const UInt128 u = static_cast<UInt128>(v);
      const unsigned k = static_cast<unsigned>(d);
      q = v >> k;
      qb = ((u >> (k - 1u)) & 1u) != 0;
      r = (u & ((UInt128{1} << (k - 1u)) - 1u)) != 0;
    }
    q += round_up<Q>(neg, (q & 1) != 0, qb, r) ? 1 : 0;
  } else if (d < 0) {
    // Beyond 63 appended bits any non-zero value overflows every W <= 64 format and wraps to 0:
    // a stand-in magnitude of 2^100 has exactly those properties.
    if (d <= -64) {
      q = v == 0 ? 0 : (v > 0 ? Int128{1} << 100 : -(Int128{1} << 100));
    } else {
      q = v * (Int128{1} << static_cast<unsigned>(-d));
    }
  } else {
    q = v;
  }
  return overflow<W, S, O>(q);
}

/// Conversion of a raw source value with kD more fractional bits than the destination (kD may be
/// negative). Fast 64-bit path for wrap-around destinations; exact 128-bit path otherwise.
template <int W, bool S, ap_q_mode Q, ap_o_mode O, int kD, int kSrcW, bool kSrcSigned>
inline std::uint64_t convert_raw(std::uint64_t src) {
  const bool neg = kSrcSigned && static_cast<std::int64_t>(src) < 0;
  if (O == AP_WRAP && kD <= 0) {
    return kD <= -64 ? 0 : src << static_cast<unsigned>(kD <= 0 && kD > -64 ? -kD : 0);
  }
  if (O == AP_WRAP && kD > 0 && kD < 64) {
    const unsigned k = static_cast<unsigned>(kD > 0 && kD < 64 ? kD : 1);
    const std::uint64_t q =
        kSrcSigned ? static_cast<std::uint64_t>(static_cast<std::int64_t>(src) >> k) : src >> k;
    if (Q == AP_TRN) return q;
    const bool qb = ((src >> (k - 1u)) & 1u) != 0;
    const bool r = (src & ((std::uint64_t{1} << (k - 1u)) - 1u)) != 0;
    return q + (round_up<Q>(neg, (q & 1u) != 0, qb, r) ? 1u : 0u);
  }
  // Saturating modes: exact in 64 bits when the rounded value provably stays below 2^62.
  constexpr bool kFits64 = kSrcW + (kSrcSigned ? 0 : 1) + (kD < 0 ? -kD : 0) <= 62 && kD < 64;
  if (kFits64) {
    const auto v = static_cast<std::int64_t>(src);  // sign- or zero-extended source value
    std::int64_t q;
    if (kD > 0) {
      const unsigned k = static_cast<unsigned>(kD > 0 && kD < 64 ? kD : 1);
      q = v >> k;
      const bool qb = ((src >> (k - 1u)) & 1u) != 0;
      const bool r = (src & ((std::uint64_t{1} << (k - 1u)) - 1u)) != 0;
      q += round_up<Q>(neg, (q & 1) != 0, qb, r) ? 1 : 0;
    } else {
      q = v * (std::int64_t{1} << static_cast<unsigned>(kD < 0 && kD > -63 ? -kD : 0));
    }
    return overflow<W, S, O>(q);
  }
  const Int128 v = kSrcSigned ? Int128{static_cast<std::int64_t>(src)} : Int128{src};
  return quantize<W, S, Q, O>(v, kD);
}

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
std::true_type ap_fixed_base_probe(const volatile ap_fixed_base<W, I, S, Q, O, N>*);
std::false_type ap_fixed_base_probe(...);
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
ap_fixed_base<W, I, S, Q, O, N> ap_fixed_base_of(const volatile ap_fixed_base<W, I, S, Q, O, N>*);

template <typename T>
struct IsApFixedBase : decltype(ap_fixed_base_probe(static_cast<T*>(nullptr))) {};

template <typename T>
struct FxTraits;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
struct FxTraits<ap_fixed_base<W, I, S, Q, O, N>> {
  static constexpr int kW = W;
  static constexpr int kI = I;
  static constexpr bool kS = S;
};

/// How an operand of a mixed ap_fixed expression is seen: ap_fixed types as themselves, every
/// ap_int operand (ap types, part/bit selects, built-in integers) as ap_fixed_base<W, W, S>.
template <typename T, typename Enable = void>
struct FxOperand {
  static constexpr bool kIs = false;
  static constexpr bool kIsFx = false;
};
template <typename T>
struct FxOperand<T, typename std::enable_if<IsApFixedBase<T>::value>::type> {
  static constexpr bool kIs = true;
  static constexpr bool kIsFx = true;
  using Type = decltype(ap_fixed_base_of(static_cast<T*>(nullptr)));
  static constexpr const Type& get(const T& v) { return v; }
};
template <typename T>
struct FxOperand<T, typename std::enable_if<Operand<T>::kIs>::type> {
  static constexpr bool kIs = true;
  static constexpr bool kIsFx = false;
  using IntType = OperandType<T>;
  using Type = ap_fixed_base<BaseTraits<IntType>::kWidth, BaseTraits<IntType>::kWidth,
                             BaseTraits<IntType>::kSigned>;
  static constexpr Type get(const T& v) { return from_bits<Type>(Operand<T>::get(v).emu_bits()); }
};

template <typename T>
using FxOperandType = typename FxOperand<T>::Type;

template <typename A, typename B>
using EnableFxBinary = typename std::enable_if<FxOperand<A>::kIs && FxOperand<B>::kIs &&
                                                   (FxOperand<A>::kIsFx || FxOperand<B>::kIsFx),
                                               int>::type;
template <typename T>
using EnableFxOperand = typename std::enable_if<FxOperand<T>::kIs, int>::type;
template <typename T>
using EnableFx = typename std::enable_if<IsApFixedBase<T>::value, int>::type;

/// Full-precision result types of ap_fixed operators, exactly Vitis' ap_fixed_base::RType.
template <int W1, int I1, bool S1, int W2, int I2, bool S2>
struct FxResultTypes {
  static constexpr int kF1 = W1 - I1;
  static constexpr int kF2 = W2 - I2;
  static constexpr int kF = max_int(kF1, kF2);
  static constexpr int kLogicI = max_int(I1 + (S2 && !S1 ? 1 : 0), I2 + (S1 && !S2 ? 1 : 0));
  static constexpr int kPlusI = kLogicI + 1;
  static constexpr int kDivW = (S2 ? 1 : 0) + W1 + max_int(kF2, 0);
  static constexpr int kDivI = (S2 ? 1 : 0) + I1 + kF2;
  using Mult = typename FxFactory<W1 + W2, I1 + I2, S1 || S2>::Type;
  using Plus = typename FxFactory<kPlusI + kF, kPlusI, S1 || S2>::Type;
  using Minus = typename FxFactory<kPlusI + kF, kPlusI, true>::Type;
  using Logic = typename FxFactory<kLogicI + kF, kLogicI, S1 || S2>::Type;
  using Div = typename FxFactory<kDivW, kDivI, S1 || S2>::Type;
};

template <typename A, typename B>
using FxBinaryTypes = FxResultTypes<FxTraits<FxOperandType<A>>::kW, FxTraits<FxOperandType<A>>::kI,
                                    FxTraits<FxOperandType<A>>::kS, FxTraits<FxOperandType<B>>::kW,
                                    FxTraits<FxOperandType<B>>::kI, FxTraits<FxOperandType<B>>::kS>;

/// bits << k for 0 <= k (k >= 64 gives 0, which is exact modulo 2^64).
constexpr std::uint64_t shl64(std::uint64_t bits, int k) {
  return k >= 64 ? 0 : bits << static_cast<unsigned>(k);
}

}  // namespace ap_emu_detail

/// Common base of ap_fixed and ap_ufixed (Vitis: ap_fixed_base<W, I, S, Q, O, N>).
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
class ap_fixed_base {
  static_assert(W >= 1 && W <= ap_emu_detail::kMaxWidth,
                "hls/emu: ap_fixed widths are limited to 1..64, including the full-precision "
                "results of ap_fixed arithmetic (see hls/emu/README.md)");
  static_assert(O == AP_SAT || O == AP_SAT_ZERO || O == AP_SAT_SYM || O == AP_WRAP,
                "hls/emu: AP_WRAP_SM is not emulated (see hls/emu/README.md)");
  static_assert(N == 0, "hls/emu: only N = 0 (no saturation bits) is emulated");

  static constexpr int kF = W - I;

 public:
  using Storage = typename std::conditional<S, std::int64_t, std::uint64_t>::type;

  static const int width = W;
  static const int iwidth = I;
  static const ap_q_mode qmode = Q;
  static const ap_o_mode omode = O;

  /// Result types of `*this OP ap_fixed_base<W2, I2, S2>` (Vitis names).
  template <int W2, int I2, bool S2>
  struct RType {
    using Types = ap_emu_detail::FxResultTypes<W, I, S, W2, I2, S2>;
    using mult = typename Types::Mult;
    using plus = typename Types::Plus;
    using minus = typename Types::Minus;
    using logic = typename Types::Logic;
    using div = typename Types::Div;
    using arg1 = typename ap_emu_detail::FxFactory<W, I, S>::Type;
  };

  /// Zero (Vitis leaves the value undefined; zero keeps simulation deterministic).
  constexpr ap_fixed_base() : v_(0) {}

  /// From another fixed-point format: quantize with Q, then overflow with O.
  template <int W2, int I2, bool S2, ap_q_mode Q2, ap_o_mode O2, int N2>
  ap_fixed_base(const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& op)
      : v_(wrap(ap_emu_detail::convert_raw<W, S, Q, O, (W2 - I2) - kF, W2, S2>(op.emu_bits()))) {}
  /// From an integer type (an integer is ap_fixed<W2, W2>).
  template <int W2, bool S2>
  ap_fixed_base(const ap_int_base<W2, S2>& op)
      : v_(wrap(ap_emu_detail::convert_raw<W, S, Q, O, -kF, W2, S2>(op.emu_bits()))) {}
  template <int W2, bool S2>
  ap_fixed_base(const ap_range_ref<W2, S2>& op) : ap_fixed_base(op.get()) {}
  template <int W2, bool S2>
  ap_fixed_base(const ap_bit_ref<W2, S2>& op) : ap_fixed_base(ap_uint<1>(op.to_bool())) {}

#define LDC_EMU_FX_CTOR_FROM_INT(Type) \
  ap_fixed_base(Type op) : ap_fixed_base(ap_emu_detail::Operand<Type>::get(op)) {}
  LDC_EMU_FX_CTOR_FROM_INT(bool)
  LDC_EMU_FX_CTOR_FROM_INT(char)
  LDC_EMU_FX_CTOR_FROM_INT(signed char)
  LDC_EMU_FX_CTOR_FROM_INT(unsigned char)
  LDC_EMU_FX_CTOR_FROM_INT(short)
  LDC_EMU_FX_CTOR_FROM_INT(unsigned short)
  LDC_EMU_FX_CTOR_FROM_INT(int)
  LDC_EMU_FX_CTOR_FROM_INT(unsigned int)
  LDC_EMU_FX_CTOR_FROM_INT(long)
  LDC_EMU_FX_CTOR_FROM_INT(unsigned long)
  LDC_EMU_FX_CTOR_FROM_INT(long long)
  LDC_EMU_FX_CTOR_FROM_INT(unsigned long long)
#undef LDC_EMU_FX_CTOR_FROM_INT

  /// From double (host-side convenience): the exact binary value, quantized with Q and
  /// overflow-handled with O. NaN gives 0; +-infinity overflows.
  ap_fixed_base(double d) : v_(wrap(from_double(d))) {}
  ap_fixed_base(float f) : v_(wrap(from_double(static_cast<double>(f)))) {}

  // ---- Raw bits -------------------------------------------------------------------------------
  /// Vitis: sets the raw W-bit pattern.
  ap_fixed_base& setBits(unsigned long long bits) {
    emu_set_bits(bits);
    return *this;
  }
  /// Vitis: a value with the given raw W-bit pattern.
  static ap_fixed_base bitsToFixed(unsigned long long bits) {
    ap_fixed_base r;
    r.emu_set_bits(bits);
    return r;
  }
  /// Non-vendor: the raw bits, extended to 64 bits (sign-extended when signed).
  constexpr std::uint64_t emu_bits() const {
    return static_cast<std::uint64_t>(v_);
  }
  /// Non-vendor: sets the raw bits; bits above W are discarded.
  constexpr void emu_set_bits(std::uint64_t bits) {
    v_ = wrap(bits);
  }

  // ---- Conversions out ------------------------------------------------------------------------
  /// The integer part, truncated towards zero like a C cast (Vitis to_ap_int_base(true)).
  /// Result width max(I, 1), capped at 64.
  constexpr ap_int_base<ap_emu_detail::cap_width(ap_emu_detail::max_int(I, 1)), S> to_ap_int_base()
      const {
    using R = ap_int_base<ap_emu_detail::cap_width(ap_emu_detail::max_int(I, 1)), S>;
    if (kF <= 0) {
      return ap_emu_detail::from_bits<R>(ap_emu_detail::shl64(emu_bits(), kF <= 0 ? -kF : 0));
    }
    const bool neg = S && v_ < 0;
    const std::uint64_t mag = neg ? std::uint64_t{0} - emu_bits() : emu_bits();
    const std::uint64_t int_mag = kF >= 64 ? 0 : mag >> static_cast<unsigned>(kF > 0 ? kF : 0);
    return ap_emu_detail::from_bits<R>(neg ? std::uint64_t{0} - int_mag : int_mag);
  }
  constexpr char to_char() const {
    return to_ap_int_base().to_char();
  }
  constexpr int to_int() const {
    return to_ap_int_base().to_int();
  }
  constexpr unsigned to_uint() const {
    return to_ap_int_base().to_uint();
  }
  constexpr long to_long() const {
    return to_ap_int_base().to_long();
  }
  constexpr unsigned long to_ulong() const {
    return to_ap_int_base().to_ulong();
  }
  constexpr long long to_int64() const {
    return to_ap_int_base().to_int64();
  }
  constexpr unsigned long long to_uint64() const {
    return to_ap_int_base().to_uint64();
  }
  /// Nearest double (ties to even), like Vitis.
  double to_double() const {
    return std::ldexp(static_cast<double>(v_), -kF);
  }
  /// Nearest float (ties to even).
  float to_float() const {
    return std::ldexp(static_cast<float>(v_), -kF);
  }
  /// Non-zero test (`if (x)`); other implicit conversions of Vitis are deliberately absent.
  explicit constexpr operator bool() const {
    return v_ != 0;
  }

  constexpr int length() const {
    return W;
  }
  constexpr int wl() const {
    return W;
  }
  constexpr int iwl() const {
    return I;
  }
  constexpr ap_q_mode q_mode() const {
    return Q;
  }
  constexpr ap_o_mode o_mode() const {
    return O;
  }
  constexpr int n_bits() const {
    return N;
  }
  constexpr bool is_zero() const {
    return v_ == 0;
  }
  constexpr bool is_neg() const {
    return S && v_ < 0;
  }
  int countLeadingZeros() const {
    return ap_uint<W>(emu_bits()).countLeadingZeros();
  }

  // ---- Bit and part select on the raw bits ----------------------------------------------------
  af_bit_ref<W, I, S, Q, O, N> operator[](int index) {
    return af_bit_ref<W, I, S, Q, O, N>(this, index);
  }
  constexpr bool operator[](int index) const {
    return test(index);
  }
  af_bit_ref<W, I, S, Q, O, N> bit(int index) {
    return af_bit_ref<W, I, S, Q, O, N>(this, index);
  }
  constexpr bool bit(int index) const {
    return test(index);
  }
  constexpr bool test(int index) const {
    assert(index >= 0 && index < W && "ap_fixed: bit index out of range");
    return ((emu_bits() >> static_cast<unsigned>(index)) & 1u) != 0;
  }
  /// Raw bits [hi:lo]; range() is all W raw bits (read and write).
  af_range_ref<W, I, S, Q, O, N> range(int hi, int lo) {
    return af_range_ref<W, I, S, Q, O, N>(this, hi, lo);
  }
  af_range_ref<W, I, S, Q, O, N> range(int hi, int lo) const {
    return af_range_ref<W, I, S, Q, O, N>(const_cast<ap_fixed_base*>(this), hi, lo);
  }
  af_range_ref<W, I, S, Q, O, N> range() {
    return range(W - 1, 0);
  }
  af_range_ref<W, I, S, Q, O, N> range() const {
    return range(W - 1, 0);
  }
  af_range_ref<W, I, S, Q, O, N> operator()(int hi, int lo) {
    return range(hi, lo);
  }
  af_range_ref<W, I, S, Q, O, N> operator()(int hi, int lo) const {
    return range(hi, lo);
  }

  // ---- Unary ------------------------------------------------------------------------------------
  constexpr bool operator!() const {
    return v_ == 0;
  }
  typename RType<W, I, S>::arg1 operator+() const {
    return ap_emu_detail::from_bits<typename RType<W, I, S>::arg1>(emu_bits());
  }
  /// -x is ap_fixed<W + 1, I + 1> (exact).
  ap_fixed<W + 1, I + 1> operator-() const {
    return ap_emu_detail::from_bits<ap_fixed<W + 1, I + 1>>(std::uint64_t{0} - emu_bits());
  }
  /// Bitwise complement of the raw bits, same format.
  typename RType<W, I, S>::arg1 operator~() const {
    return ap_emu_detail::from_bits<typename RType<W, I, S>::arg1>(~emu_bits());
  }

  /// Adds/subtracts one (requires 0 <= W - I < 64, as Vitis needs a 1 of W - I + 1 bits).
  ap_fixed_base& operator++() {
    return add_one(1);
  }
  ap_fixed_base& operator--() {
    return add_one(-1);
  }
  ap_fixed_base operator++(int) {
    const ap_fixed_base old = *this;
    add_one(1);
    return old;
  }
  ap_fixed_base operator--(int) {
    const ap_fixed_base old = *this;
    add_one(-1);
    return old;
  }

  /// Same format, binary point moved: the raw bits reinterpreted (Vitis lshift/rshift).
  template <int kShift>
  typename ap_emu_detail::FxFactory<W, I + kShift, S>::Type lshift() const;
  template <int kShift>
  typename ap_emu_detail::FxFactory<W, I - kShift, S>::Type rshift() const;

  // ---- Compound assignment: full-precision result, then quantized/overflowed into this format
  // ----
  template <typename T, ap_emu_detail::EnableFxOperand<T> = 0>
  ap_fixed_base& operator+=(const T& op);
  template <typename T, ap_emu_detail::EnableFxOperand<T> = 0>
  ap_fixed_base& operator-=(const T& op);
  template <typename T, ap_emu_detail::EnableFxOperand<T> = 0>
  ap_fixed_base& operator*=(const T& op);
  template <typename T, ap_emu_detail::EnableFxOperand<T> = 0>
  ap_fixed_base& operator/=(const T& op);
  template <typename T, ap_emu_detail::EnableFxOperand<T> = 0>
  ap_fixed_base& operator&=(const T& op);
  template <typename T, ap_emu_detail::EnableFxOperand<T> = 0>
  ap_fixed_base& operator|=(const T& op);
  template <typename T, ap_emu_detail::EnableFxOperand<T> = 0>
  ap_fixed_base& operator^=(const T& op);
  /// Shift-assign moves raw bits without quantization or overflow handling (Vitis).
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  ap_fixed_base& operator<<=(const T& op);
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  ap_fixed_base& operator>>=(const T& op);

 private:
  static constexpr Storage wrap(std::uint64_t bits) {
    return ap_emu_detail::Wrap<W, S>::apply(bits);
  }

  static std::uint64_t from_double(double d) {
    if (std::isnan(d)) return 0;
    if (std::isinf(d)) return ap_emu_detail::quantize<W, S, Q, O>(d > 0 ? 1 : -1, -1000);
    int e = 0;
    const double m = std::frexp(d, &e);                           // d = m * 2^e, 0.5 <= |m| < 1
    const auto mant = static_cast<long long>(std::ldexp(m, 53));  // exact
    return ap_emu_detail::quantize<W, S, Q, O>(mant, (53 - e) - kF);
  }

  ap_fixed_base& add_one(int sign) {
    static_assert(kF >= 0 && kF < 64, "hls/emu: ++/-- need 0 <= W - I < 64");
    const ap_emu_detail::Int128 one = ap_emu_detail::Int128{1} << (kF >= 0 && kF < 64 ? kF : 0);
    const ap_emu_detail::Int128 v =
        static_cast<ap_emu_detail::Int128>(v_) + (sign > 0 ? one : -one);
    emu_set_bits(ap_emu_detail::quantize<W, S, Q, O>(v, 0));
    return *this;
  }

  Storage v_;
};

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
const int ap_fixed_base<W, I, S, Q, O, N>::width;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
const int ap_fixed_base<W, I, S, Q, O, N>::iwidth;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
const ap_q_mode ap_fixed_base<W, I, S, Q, O, N>::qmode;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
const ap_o_mode ap_fixed_base<W, I, S, Q, O, N>::omode;

/// Signed fixed point: W bits, I of them integer bits (including the sign).
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
class ap_fixed : public ap_fixed_base<W, I, true, Q, O, N> {
 public:
  using Base = ap_fixed_base<W, I, true, Q, O, N>;
  constexpr ap_fixed() : Base() {}
  /// From anything the base is constructible from (fixed, ap_int, integers, double, float).
  template <typename T,
            typename std::enable_if<std::is_constructible<Base, const T&>::value, int>::type = 0>
  ap_fixed(const T& op) : Base(op) {}
};

/// Unsigned fixed point: W bits, I of them integer bits.
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
class ap_ufixed : public ap_fixed_base<W, I, false, Q, O, N> {
 public:
  using Base = ap_fixed_base<W, I, false, Q, O, N>;
  constexpr ap_ufixed() : Base() {}
  /// From anything the base is constructible from (fixed, ap_int, integers, double, float).
  template <typename T,
            typename std::enable_if<std::is_constructible<Base, const T&>::value, int>::type = 0>
  ap_ufixed(const T& op) : Base(op) {}
};

/// Part select of the raw bits of an ap_fixed (reads as an unsigned integer, writes raw bits).
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
class af_range_ref {
 public:
  af_range_ref(ap_fixed_base<W, I, S, Q, O, N>* ref, int hi, int lo) : ref_(ref), hi_(hi), lo_(lo) {
    assert(lo >= 0 && hi < W && hi >= lo && "ap_fixed: range(hi, lo) out of bounds");
  }
  af_range_ref(const af_range_ref&) = default;

  /// The selected raw bits, zero-extended.
  constexpr ap_uint<W> get() const { return ap_emu_detail::from_bits<ap_uint<W>>(bits()); }
  constexpr operator unsigned long long() const { return bits(); }
  constexpr bool to_bool() const { return bits() != 0; }
  constexpr int to_int() const { return static_cast<int>(bits()); }
  constexpr unsigned to_uint() const { return static_cast<unsigned>(bits()); }
  constexpr long to_long() const { return static_cast<long>(bits()); }
  constexpr unsigned long to_ulong() const { return static_cast<unsigned long>(bits()); }
  constexpr long long to_int64() const { return static_cast<long long>(bits()); }
  constexpr unsigned long long to_uint64() const { return bits(); }
  constexpr int length() const { return hi_ - lo_ + 1; }

  /// Writes the low length() bits of an integer value into the selected raw bits.
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  af_range_ref& operator=(const T& v) {
    set(ap_emu_detail::Operand<T>::get(v).emu_bits());
    return *this;
  }
  af_range_ref& operator=(const af_range_ref& v) {
    set(v.bits());
    return *this;
  }

 private:
  constexpr std::uint64_t bits() const {
    return (ref_->emu_bits() >> static_cast<unsigned>(lo_)) & ap_emu_detail::low_mask(length());
  }
  void set(std::uint64_t v) {
    const std::uint64_t m = ap_emu_detail::low_mask(length()) << static_cast<unsigned>(lo_);
    ref_->emu_set_bits((ref_->emu_bits() & ~m) | ((v << static_cast<unsigned>(lo_)) & m));
  }

  ap_fixed_base<W, I, S, Q, O, N>* ref_;
  int hi_;
  int lo_;
};

/// Bit select of the raw bits of an ap_fixed.
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
class af_bit_ref {
 public:
  af_bit_ref(ap_fixed_base<W, I, S, Q, O, N>* ref, int index) : ref_(ref), index_(index) {
    assert(index >= 0 && index < W && "ap_fixed: bit index out of range");
  }
  af_bit_ref(const af_bit_ref&) = default;

  constexpr operator bool() const { return ref_->test(index_); }
  constexpr bool to_bool() const { return ref_->test(index_); }
  constexpr bool operator~() const { return !ref_->test(index_); }
  constexpr int length() const { return 1; }

  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  af_bit_ref& operator=(const T& v) {
    set(ap_emu_detail::Operand<T>::get(v).emu_bits() != 0);
    return *this;
  }
  af_bit_ref& operator=(const af_bit_ref& v) {
    set(v.to_bool());
    return *this;
  }

 private:
  void set(bool b) {
    const std::uint64_t m = std::uint64_t{1} << static_cast<unsigned>(index_);
    ref_->emu_set_bits(b ? (ref_->emu_bits() | m) : (ref_->emu_bits() & ~m));
  }

  ap_fixed_base<W, I, S, Q, O, N>* ref_;
  int index_;
};

namespace ap_emu_detail {

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
struct Operand<af_range_ref<W, I, S, Q, O, N>, void> {
  static constexpr bool kIs = true;
  static constexpr bool kIsAp = true;
  using Type = ap_int_base<W, false>;
  static constexpr Type get(const af_range_ref<W, I, S, Q, O, N>& v) { return v.get(); }
};
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
struct Operand<af_bit_ref<W, I, S, Q, O, N>, void> {
  static constexpr bool kIs = true;
  static constexpr bool kIsAp = true;
  using Type = ap_int_base<1, false>;
  static constexpr Type get(const af_bit_ref<W, I, S, Q, O, N>& v) { return Type(v.to_bool()); }
};

/// Raw bits of x aligned to kF fractional bits (kF >= x's), modulo 2^64.
template <int kF, int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
constexpr std::uint64_t aligned(const ap_fixed_base<W, I, S, Q, O, N>& x) {
  return shl64(x.emu_bits(), kF - (W - I));
}

#define LDC_EMU_FX_ALIGNED_OP(Name, Op, Kind)                                                     \
  template <int W1, int I1, bool S1, ap_q_mode Q1, ap_o_mode O1, int N1, int W2, int I2, bool S2, \
            ap_q_mode Q2, ap_o_mode O2, int N2>                                                   \
  constexpr typename FxResultTypes<W1, I1, S1, W2, I2, S2>::Kind Name(                            \
      const ap_fixed_base<W1, I1, S1, Q1, O1, N1>& a,                                             \
      const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& b) {                                           \
    using T = FxResultTypes<W1, I1, S1, W2, I2, S2>;                                              \
    return from_bits<typename T::Kind>(aligned<T::kF>(a) Op aligned<T::kF>(b));                   \
  }
LDC_EMU_FX_ALIGNED_OP(fx_plus, +, Plus)
LDC_EMU_FX_ALIGNED_OP(fx_minus, -, Minus)
LDC_EMU_FX_ALIGNED_OP(fx_and, &, Logic)
LDC_EMU_FX_ALIGNED_OP(fx_or, |, Logic)
LDC_EMU_FX_ALIGNED_OP(fx_xor, ^, Logic)
#undef LDC_EMU_FX_ALIGNED_OP

template <int W1, int I1, bool S1, ap_q_mode Q1, ap_o_mode O1, int N1, int W2, int I2, bool S2,
          ap_q_mode Q2, ap_o_mode O2, int N2>
constexpr typename FxResultTypes<W1, I1, S1, W2, I2, S2>::Mult fx_mult(
    const ap_fixed_base<W1, I1, S1, Q1, O1, N1>& a,
    const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& b) {
  return from_bits<typename FxResultTypes<W1, I1, S1, W2, I2, S2>::Mult>(a.emu_bits() *
                                                                         b.emu_bits());
}

/// Vitis: (a.raw << max(F2, 0)) / b.raw, truncated towards zero.
template <int W1, int I1, bool S1, ap_q_mode Q1, ap_o_mode O1, int N1, int W2, int I2, bool S2,
          ap_q_mode Q2, ap_o_mode O2, int N2>
constexpr typename FxResultTypes<W1, I1, S1, W2, I2, S2>::Div fx_div(
    const ap_fixed_base<W1, I1, S1, Q1, O1, N1>& a,
    const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& b) {
  using R = typename FxResultTypes<W1, I1, S1, W2, I2, S2>::Div;
  assert(!b.is_zero() && "ap_fixed: division by zero");
  if (b.is_zero()) return R();
  const std::uint64_t ma = a.is_neg() ? std::uint64_t{0} - a.emu_bits() : a.emu_bits();
  const std::uint64_t mb = b.is_neg() ? std::uint64_t{0} - b.emu_bits() : b.emu_bits();
  const std::uint64_t q = shl64(ma, max_int(W2 - I2, 0)) / mb;
  return from_bits<R>(a.is_neg() != b.is_neg() ? std::uint64_t{0} - q : q);
}

/// Comparison as Vitis does it: the operand with fewer fractional bits is extended (Vitis widths:
/// b to max(W2 + F1 - F2, 1) bits when F1 > F2, a to W1 + F2 - F1 + 1 when F1 < F2), then the raw
/// values are compared with ap_int rules (C-like for mixed signedness at >= 32 bits).
template <bool kLess, int WA, bool SA, int WB, bool SB, int kShiftA, int kShiftB>
constexpr bool fx_compare_raw(std::uint64_t a, std::uint64_t b, std::true_type /*fits*/) {
  return kLess ? less(from_bits<ap_int_base<WA, SA>>(shl64(a, kShiftA)),
                      from_bits<ap_int_base<WB, SB>>(shl64(b, kShiftB)))
               : equal(from_bits<ap_int_base<WA, SA>>(shl64(a, kShiftA)),
                       from_bits<ap_int_base<WB, SB>>(shl64(b, kShiftB)));
}
/// Extended widths beyond 64 bits: exact comparison of the values.
template <bool kLess, int WA, bool SA, int WB, bool SB, int kShiftA, int kShiftB>
inline bool fx_compare_raw(std::uint64_t a, std::uint64_t b, std::false_type /*fits*/) {
  const Int128 va =
      (SA ? Int128{static_cast<std::int64_t>(a)} : Int128{a}) * (Int128{1} << kShiftA);
  const Int128 vb =
      (SB ? Int128{static_cast<std::int64_t>(b)} : Int128{b}) * (Int128{1} << kShiftB);
  return kLess ? va < vb : va == vb;
}

/// a < b (kLess) or a == b (!kLess) for two fixed-point values.
template <bool kLess, int W1, int I1, bool S1, ap_q_mode Q1, ap_o_mode O1, int N1, int W2, int I2,
          bool S2, ap_q_mode Q2, ap_o_mode O2, int N2>
inline bool fx_compare(const ap_fixed_base<W1, I1, S1, Q1, O1, N1>& a,
                       const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& b) {
  constexpr int kF1 = W1 - I1;
  constexpr int kF2 = W2 - I2;
  constexpr int kWA = kF1 < kF2 ? W1 + kF2 - kF1 + 1 : W1;
  constexpr int kWB = kF1 > kF2 ? max_int(W2 + kF1 - kF2, 1) : W2;
  constexpr int kF = max_int(kF1, kF2);
  return fx_compare_raw<kLess, kWA, S1, kWB, S2, kF - kF1, kF - kF2>(
      a.emu_bits(), b.emu_bits(), std::integral_constant<bool, (kWA <= 64 && kWB <= 64)>());
}

/// x << k / x >> k on the raw bits, same format, no quantization or overflow (Vitis).
template <bool kLeft, int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N, int W2, bool S2>
inline typename FxFactory<W, I, S, Q, O>::Type fx_shift(const ap_fixed_base<W, I, S, Q, O, N>& x,
                                                        const ap_int_base<W2, S2>& amount) {
  const ap_int_base<W, S> raw = from_bits<ap_int_base<W, S>>(x.emu_bits());
  return from_bits<typename FxFactory<W, I, S, Q, O>::Type>(shift<kLeft>(raw, amount).emu_bits());
}

}  // namespace ap_emu_detail

// ---- Binary operators (Vitis full-precision result types) ---------------------------------------

#define LDC_EMU_FX_BINARY_OP(Op, Fn, Kind)                                              \
  template <typename A, typename B, ap_emu_detail::EnableFxBinary<A, B> = 0>            \
  constexpr typename ap_emu_detail::FxBinaryTypes<A, B>::Kind operator Op(const A& a,   \
                                                                          const B& b) { \
    return ap_emu_detail::Fn(ap_emu_detail::FxOperand<A>::get(a),                       \
                             ap_emu_detail::FxOperand<B>::get(b));                      \
  }
LDC_EMU_FX_BINARY_OP(+, fx_plus, Plus)
LDC_EMU_FX_BINARY_OP(-, fx_minus, Minus)
LDC_EMU_FX_BINARY_OP(*, fx_mult, Mult)
LDC_EMU_FX_BINARY_OP(/, fx_div, Div)
LDC_EMU_FX_BINARY_OP(&, fx_and, Logic)
LDC_EMU_FX_BINARY_OP(|, fx_or, Logic)
LDC_EMU_FX_BINARY_OP(^, fx_xor, Logic)
#undef LDC_EMU_FX_BINARY_OP

#define LDC_EMU_FX_COMPARE_OP(Op, Expr)                                              \
  template <typename A, typename B, ap_emu_detail::EnableFxBinary<A, B> = 0>         \
  inline bool operator Op(const A& a, const B& b) {                                  \
    const ap_emu_detail::FxOperandType<A>& fa = ap_emu_detail::FxOperand<A>::get(a); \
    const ap_emu_detail::FxOperandType<B>& fb = ap_emu_detail::FxOperand<B>::get(b); \
    return Expr;                                                                     \
  }
LDC_EMU_FX_COMPARE_OP(==, ap_emu_detail::fx_compare<false>(fa, fb))
LDC_EMU_FX_COMPARE_OP(!=, !ap_emu_detail::fx_compare<false>(fa, fb))
LDC_EMU_FX_COMPARE_OP(<, ap_emu_detail::fx_compare<true>(fa, fb))
LDC_EMU_FX_COMPARE_OP(>, ap_emu_detail::fx_compare<true>(fb, fa))
LDC_EMU_FX_COMPARE_OP(<=, !ap_emu_detail::fx_compare<true>(fb, fa))
LDC_EMU_FX_COMPARE_OP(>=, !ap_emu_detail::fx_compare<true>(fa, fb))
#undef LDC_EMU_FX_COMPARE_OP

#define LDC_EMU_FX_DOUBLE_COMPARE_OP(Op)                \
  template <typename A, ap_emu_detail::EnableFx<A> = 0> \
  inline bool operator Op(const A& a, double d) {       \
    return a.to_double() Op d;                          \
  }                                                     \
  template <typename A, ap_emu_detail::EnableFx<A> = 0> \
  inline bool operator Op(double d, const A& a) {       \
    return d Op a.to_double();                          \
  }
LDC_EMU_FX_DOUBLE_COMPARE_OP(==)
LDC_EMU_FX_DOUBLE_COMPARE_OP(!=)
LDC_EMU_FX_DOUBLE_COMPARE_OP(<)
LDC_EMU_FX_DOUBLE_COMPARE_OP(>)
LDC_EMU_FX_DOUBLE_COMPARE_OP(<=)
LDC_EMU_FX_DOUBLE_COMPARE_OP(>=)
#undef LDC_EMU_FX_DOUBLE_COMPARE_OP

/// x << n, x >> n: same format, raw bits shifted (right shifts of signed values are arithmetic);
/// a negative n shifts the other way.
template <typename A, typename B, ap_emu_detail::EnableFx<A> = 0,
          ap_emu_detail::EnableOperand<B> = 0>
inline auto operator<<(const A& a, const B& b)
    -> decltype(ap_emu_detail::fx_shift<true>(ap_emu_detail::FxOperand<A>::get(a),
                                              ap_emu_detail::Operand<B>::get(b))) {
  return ap_emu_detail::fx_shift<true>(ap_emu_detail::FxOperand<A>::get(a),
                                       ap_emu_detail::Operand<B>::get(b));
}
template <typename A, typename B, ap_emu_detail::EnableFx<A> = 0,
          ap_emu_detail::EnableOperand<B> = 0>
inline auto operator>>(const A& a, const B& b)
    -> decltype(ap_emu_detail::fx_shift<false>(ap_emu_detail::FxOperand<A>::get(a),
                                               ap_emu_detail::Operand<B>::get(b))) {
  return ap_emu_detail::fx_shift<false>(ap_emu_detail::FxOperand<A>::get(a),
                                        ap_emu_detail::Operand<B>::get(b));
}

#define LDC_EMU_FX_COMPOUND_OP(Op)                                                                \
  template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>                                \
  template <typename T, ap_emu_detail::EnableFxOperand<T>>                                        \
  ap_fixed_base<W, I, S, Q, O, N>& ap_fixed_base<W, I, S, Q, O, N>::operator Op##=(const T& op) { \
    *this = ap_fixed_base(*this Op op);                                                           \
    return *this;                                                                                 \
  }
LDC_EMU_FX_COMPOUND_OP(+)
LDC_EMU_FX_COMPOUND_OP(-)
LDC_EMU_FX_COMPOUND_OP(*)
LDC_EMU_FX_COMPOUND_OP(/)
LDC_EMU_FX_COMPOUND_OP(&)
LDC_EMU_FX_COMPOUND_OP(|)
LDC_EMU_FX_COMPOUND_OP(^)
#undef LDC_EMU_FX_COMPOUND_OP

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
template <typename T, ap_emu_detail::EnableOperand<T>>
ap_fixed_base<W, I, S, Q, O, N>& ap_fixed_base<W, I, S, Q, O, N>::operator<<=(const T& op) {
  emu_set_bits((*this << op).emu_bits());
  return *this;
}
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
template <typename T, ap_emu_detail::EnableOperand<T>>
ap_fixed_base<W, I, S, Q, O, N>& ap_fixed_base<W, I, S, Q, O, N>::operator>>=(const T& op) {
  emu_set_bits((*this >> op).emu_bits());
  return *this;
}

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
template <int kShift>
typename ap_emu_detail::FxFactory<W, I + kShift, S>::Type ap_fixed_base<W, I, S, Q, O, N>::lshift()
    const {
  return ap_emu_detail::from_bits<typename ap_emu_detail::FxFactory<W, I + kShift, S>::Type>(
      emu_bits());
}
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
template <int kShift>
typename ap_emu_detail::FxFactory<W, I - kShift, S>::Type ap_fixed_base<W, I, S, Q, O, N>::rshift()
    const {
  return ap_emu_detail::from_bits<typename ap_emu_detail::FxFactory<W, I - kShift, S>::Type>(
      emu_bits());
}

/// Prints the value as a double (Vitis prints the exact decimal expansion).
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
std::ostream& operator<<(std::ostream& os, const ap_fixed_base<W, I, S, Q, O, N>& x) {
  return os << x.to_double();
}

#endif  // LDC_EMU_AP_FIXED_H

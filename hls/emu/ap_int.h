// SPDX-License-Identifier: Apache-2.0
// Bit-accurate, header-only stand-in for the Vitis HLS ap_int/ap_uint types (widths 1..64).
//
// Source-compatible with the subset of UG1399 `ap_int.h` that ldc uses; see hls/emu/README.md for
// what is emulated and where this differs from the vendor header (64-bit cap on result widths,
// no concatenation, no string constructors, no construction from floating point).
//
// Storage is the narrowest integer holding W bits (signed kept sign-extended, unsigned kept
// zero-extended); every operation is a handful of inline 64-bit instructions.
#ifndef LDC_EMU_AP_INT_H
#define LDC_EMU_AP_INT_H

#include <cassert>
#include <cstdint>
#include <ostream>
#include <type_traits>

/// Quantization modes of ap_fixed (UG1399 order).
enum ap_q_mode {
  AP_RND,
  AP_RND_ZERO,
  AP_RND_MIN_INF,
  AP_RND_INF,
  AP_RND_CONV,
  AP_TRN,
  AP_TRN_ZERO
};
/// Overflow modes of ap_fixed (UG1399 order). AP_WRAP_SM is declared but rejected by ap_fixed.
enum ap_o_mode { AP_SAT, AP_SAT_ZERO, AP_SAT_SYM, AP_WRAP, AP_WRAP_SM };

template <int W, bool S>
class ap_int_base;
template <int W>
class ap_int;
template <int W>
class ap_uint;
template <int W, bool S>
class ap_range_ref;
template <int W, bool S>
class ap_bit_ref;
template <int W, int I, bool S = true, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
class ap_fixed_base;

namespace ap_emu_detail {

/// Widest value this emulation stores; wider Vitis result types are capped to it.
constexpr int kMaxWidth = 64;

constexpr int max_int(int a, int b) {
  return a > b ? a : b;
}
constexpr int min_int(int a, int b) {
  return a < b ? a : b;
}
constexpr int cap_width(int w) {
  return w > kMaxWidth ? kMaxWidth : w;
}

/// The low `w` bits set (w in 0..64).
constexpr std::uint64_t low_mask(int w) {
  return w >= 64 ? ~std::uint64_t{0}
                 : (std::uint64_t{1} << static_cast<unsigned>(w)) - std::uint64_t{1};
}

/// Reduces a 64-bit pattern to W bits: zero-extended (unsigned) or sign-extended (signed).
template <int W, bool S>
struct Wrap;
template <int W>
struct Wrap<W, false> {
  static constexpr std::uint64_t apply(std::uint64_t bits) { return bits & low_mask(W); }
};
template <int W>
struct Wrap<W, true> {
  // Two's-complement conversion and arithmetic right shift (defined by GCC and Clang).
  static constexpr std::int64_t apply(std::uint64_t bits) {
    return static_cast<std::int64_t>(bits << static_cast<unsigned>(64 - W)) >>
           static_cast<unsigned>(64 - W);
  }
};

/// Narrowest built-in integer of at least W bits, signed or unsigned.
template <int W, bool S>
struct CompactStorage {
  using Unsigned = typename std::conditional<
      (W <= 8), std::uint8_t,
      typename std::conditional<
          (W <= 16), std::uint16_t,
          typename std::conditional<(W <= 32), std::uint32_t, std::uint64_t>::type>::type>::type;
  using Signed = typename std::make_signed<Unsigned>::type;
  using type = typename std::conditional<S, Signed, Unsigned>::type;
};

/// ap_int<W> for signed, ap_uint<W> for unsigned (Vitis' _ap_int_factory).
template <int W, bool S>
struct Factory {
  using Type = ap_int<W>;
};
template <int W>
struct Factory<W, false> {
  using Type = ap_uint<W>;
};

/// Result types of binary operators, exactly Vitis' ap_int_base::RType, with widths capped at 64.
template <int W1, bool S1, int W2, bool S2>
struct ResultTypes {
  static constexpr int kMultW = cap_width(W1 + W2);
  static constexpr int kPlusW =
      cap_width(max_int(W1 + (S2 && !S1 ? 1 : 0), W2 + (S1 && !S2 ? 1 : 0)) + 1);
  static constexpr int kLogicW = max_int(W1 + (S2 && !S1 ? 1 : 0), W2 + (S1 && !S2 ? 1 : 0));
  static constexpr int kDivW = cap_width(W1 + (S2 ? 1 : 0));
  static constexpr int kModW = min_int(W1, W2 + (!S2 && S1 ? 1 : 0));
  using Mult = typename Factory<kMultW, S1 || S2>::Type;
  using Plus = typename Factory<kPlusW, S1 || S2>::Type;
  using Minus = typename Factory<kPlusW, true>::Type;
  using Logic = typename Factory<cap_width(kLogicW), S1 || S2>::Type;
  using Div = typename Factory<kDivW, S1 || S2>::Type;
  using Mod = typename Factory<kModW, S1>::Type;
};

/// Builds an ap type of type R from a 64-bit pattern (wrapped to R's width).
template <typename R>
constexpr R from_bits(std::uint64_t bits) {
  R r;
  r.emu_set_bits(bits);
  return r;
}

template <int W, bool S>
std::true_type ap_int_base_probe(const volatile ap_int_base<W, S>*);
std::false_type ap_int_base_probe(...);
template <int W, bool S>
ap_int_base<W, S> ap_int_base_of(const volatile ap_int_base<W, S>*);

template <typename T>
struct IsApIntBase : decltype(ap_int_base_probe(static_cast<T*>(nullptr))) {};

template <typename T, bool kIsEnum = std::is_enum<T>::value>
struct UnscopedEnum : std::false_type {};
template <typename T>
struct UnscopedEnum<T, true>
    : std::integral_constant<bool, std::is_convertible<T, long long>::value> {};

/// How an operand of a mixed ap_int expression is seen: the ap_int_base it converts to.
/// Built-in integers become ap_int_base<bits, signed> (as Vitis' OP_BIN_WITH_INT), part-selects
/// ap_int_base<W, false>, bit-selects ap_int_base<1, false>. kIs: a valid operand; kIsAp: an ap
/// type.
template <typename T, typename Enable = void>
struct Operand {
  static constexpr bool kIs = false;
  static constexpr bool kIsAp = false;
};
template <typename T>
struct Operand<T, typename std::enable_if<std::is_integral<T>::value>::type> {
  static constexpr bool kIs = true;
  static constexpr bool kIsAp = false;
  using Type = ap_int_base<std::is_same<T, bool>::value ? 1 : static_cast<int>(sizeof(T) * 8),
                           std::is_signed<T>::value>;
  static constexpr Type get(T v) { return Type(v); }
};
template <typename T>
struct Operand<T, typename std::enable_if<UnscopedEnum<T>::value>::type> {
  using Underlying = typename std::underlying_type<T>::type;
  static constexpr bool kIs = true;
  static constexpr bool kIsAp = false;
  using Type =
      ap_int_base<static_cast<int>(sizeof(Underlying) * 8), std::is_signed<Underlying>::value>;
  static constexpr Type get(T v) { return Type(static_cast<Underlying>(v)); }
};
template <typename T>
struct Operand<T, typename std::enable_if<IsApIntBase<T>::value>::type> {
  static constexpr bool kIs = true;
  static constexpr bool kIsAp = true;
  using Type = decltype(ap_int_base_of(static_cast<T*>(nullptr)));
  static constexpr const Type& get(const T& v) { return v; }
};
template <typename T>
using OperandType = typename Operand<T>::Type;

/// Enables a binary operator when both sides are operands and at least one is an ap type.
template <typename A, typename B>
using EnableBinary = typename std::enable_if<
    Operand<A>::kIs && Operand<B>::kIs && (Operand<A>::kIsAp || Operand<B>::kIsAp), int>::type;

/// Enables a shift: the left side is an ap type, the right side any operand.
template <typename A, typename B>
using EnableShift = typename std::enable_if<Operand<A>::kIsAp && Operand<B>::kIs, int>::type;

template <typename T>
using EnableOperand = typename std::enable_if<Operand<T>::kIs, int>::type;

template <typename T>
struct BaseTraits;
template <int W, bool S>
struct BaseTraits<ap_int_base<W, S>> {
  static constexpr int kWidth = W;
  static constexpr bool kSigned = S;
};

/// Vitis result types of `A op B` for two operands.
template <typename A, typename B>
using BinaryTypes =
    ResultTypes<BaseTraits<OperandType<A>>::kWidth, BaseTraits<OperandType<A>>::kSigned,
                BaseTraits<OperandType<B>>::kWidth, BaseTraits<OperandType<B>>::kSigned>;

}  // namespace ap_emu_detail

/// Common base of ap_int<W> and ap_uint<W> (Vitis: ap_int_base<W, S>).
template <int W, bool S>
class ap_int_base {
  static_assert(W >= 1 && W <= ap_emu_detail::kMaxWidth,
                "hls/emu: ap_int/ap_uint widths are limited to 1..64 (see hls/emu/README.md)");

 public:
  /// Storage: the narrowest of 8/16/32/64-bit integers that holds W bits, sign-extended when
  /// signed, zero-extended when unsigned. Arithmetic is done in 64 bits; only storage is compact
  /// (an AXI beat of ap_uint members is then a few bytes, not 8 per member).
  using Storage = typename ap_emu_detail::CompactStorage<W, S>::type;
  /// Type of the implicit conversion: 64-bit, like current Vitis (retval<8, S>).
  using RetType = typename std::conditional<S, long long, unsigned long long>::type;

  static const int width = W;

  /// Result types of `*this OP ap_int_base<W2, S2>` (Vitis names).
  template <int W2, bool S2>
  struct RType {
    using Types = ap_emu_detail::ResultTypes<W, S, W2, S2>;
    enum {
      mult_w = Types::kMultW,
      mult_s = S || S2,
      plus_w = Types::kPlusW,
      plus_s = S || S2,
      minus_w = Types::kPlusW,
      minus_s = true,
      div_w = Types::kDivW,
      div_s = S || S2,
      mod_w = Types::kModW,
      mod_s = S,
      logic_w = Types::kLogicW,
      logic_s = S || S2
    };
    using mult = typename Types::Mult;
    using plus = typename Types::Plus;
    using minus = typename Types::Minus;
    using logic = typename Types::Logic;
    using div = typename Types::Div;
    using mod = typename Types::Mod;
    using arg1 = typename ap_emu_detail::Factory<W, S>::Type;
  };

  /// Zero (Vitis leaves the value undefined; zero keeps simulation deterministic).
  constexpr ap_int_base() : v_(0) {}

#define LDC_EMU_CTOR_FROM_INT(Type) \
  constexpr ap_int_base(Type op) : v_(wrap(static_cast<std::uint64_t>(op))) {}
  LDC_EMU_CTOR_FROM_INT(bool)
  LDC_EMU_CTOR_FROM_INT(char)
  LDC_EMU_CTOR_FROM_INT(signed char)
  LDC_EMU_CTOR_FROM_INT(unsigned char)
  LDC_EMU_CTOR_FROM_INT(short)
  LDC_EMU_CTOR_FROM_INT(unsigned short)
  LDC_EMU_CTOR_FROM_INT(int)
  LDC_EMU_CTOR_FROM_INT(unsigned int)
  LDC_EMU_CTOR_FROM_INT(long)
  LDC_EMU_CTOR_FROM_INT(unsigned long)
  LDC_EMU_CTOR_FROM_INT(long long)
  LDC_EMU_CTOR_FROM_INT(unsigned long long)
#undef LDC_EMU_CTOR_FROM_INT

  /// From another width/signedness: sign- or zero-extend, then truncate (wrap) to W bits.
  template <int W2, bool S2>
  constexpr ap_int_base(const ap_int_base<W2, S2>& op) : v_(wrap(op.emu_bits())) {}
  template <int W2, bool S2>
  constexpr ap_int_base(const ap_range_ref<W2, S2>& ref) : v_(wrap(ref.get().emu_bits())) {}
  template <int W2, bool S2>
  constexpr ap_int_base(const ap_bit_ref<W2, S2>& ref) : v_(ref.to_bool() ? 1 : 0) {}
  /// From ap_fixed: the integer part, truncated towards zero like a C cast (Vitis to_ap_int_base).
  template <int W2, int I2, bool S2, ap_q_mode Q2, ap_o_mode O2, int N2>
  constexpr ap_int_base(const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& op)
      : v_(wrap(op.to_ap_int_base().emu_bits())) {}

  /// Implicit conversion to a 64-bit built-in integer (lets `arr[idx]` and `if (x)` work).
  constexpr operator RetType() const {
    return static_cast<RetType>(v_);
  }

  constexpr bool to_bool() const {
    return v_ != 0;
  }
  constexpr char to_char() const {
    return static_cast<char>(v_);
  }
  constexpr signed char to_schar() const {
    return static_cast<signed char>(v_);
  }
  constexpr unsigned char to_uchar() const {
    return static_cast<unsigned char>(v_);
  }
  constexpr short to_short() const {
    return static_cast<short>(v_);
  }
  constexpr unsigned short to_ushort() const {
    return static_cast<unsigned short>(v_);
  }
  constexpr int to_int() const {
    return static_cast<int>(v_);
  }
  constexpr unsigned to_uint() const {
    return static_cast<unsigned>(v_);
  }
  constexpr long to_long() const {
    return static_cast<long>(v_);
  }
  constexpr unsigned long to_ulong() const {
    return static_cast<unsigned long>(v_);
  }
  constexpr long long to_int64() const {
    return static_cast<long long>(v_);
  }
  constexpr unsigned long long to_uint64() const {
    return static_cast<unsigned long long>(v_);
  }
  constexpr double to_double() const {
    return static_cast<double>(v_);
  }
  constexpr float to_float() const {
    return static_cast<float>(v_);
  }

  constexpr int length() const {
    return W;
  }
  constexpr bool iszero() const {
    return v_ == 0;
  }
  constexpr bool is_zero() const {
    return v_ == 0;
  }
  /// True when negative (signed types only).
  constexpr bool sign() const {
    return S && v_ < 0;
  }

  /// Non-vendor: the raw W-bit pattern, extended to 64 bits (sign-extended when signed).
  constexpr std::uint64_t emu_bits() const {
    return static_cast<std::uint64_t>(v_);
  }
  /// Non-vendor: sets the value from a bit pattern; bits above W are discarded.
  constexpr void emu_set_bits(std::uint64_t bits) {
    v_ = wrap(bits);
  }

  // ---- Bit and part select ----------------------------------------------------------------------
  ap_bit_ref<W, S> operator[](int index) {
    return ap_bit_ref<W, S>(this, index);
  }
  template <int W2, bool S2>
  ap_bit_ref<W, S> operator[](const ap_int_base<W2, S2>& index) {
    return ap_bit_ref<W, S>(this, index.to_int());
  }
  constexpr bool operator[](int index) const {
    return test(index);
  }
  template <int W2, bool S2>
  constexpr bool operator[](const ap_int_base<W2, S2>& index) const {
    return test(index.to_int());
  }
  ap_bit_ref<W, S> bit(int index) {
    return ap_bit_ref<W, S>(this, index);
  }
  constexpr bool bit(int index) const {
    return test(index);
  }

  constexpr bool test(int i) const {
    assert(i >= 0 && i < W && "ap_int: bit index out of range");
    return ((emu_bits() >> static_cast<unsigned>(i)) & 1u) != 0;
  }
  constexpr bool get_bit(int i) const {
    return test(i);
  }
  constexpr void set_bit(int i, bool v) {
    assert(i >= 0 && i < W && "ap_int: bit index out of range");
    const std::uint64_t m = std::uint64_t{1} << static_cast<unsigned>(i);
    emu_set_bits(v ? (emu_bits() | m) : (emu_bits() & ~m));
  }
  constexpr void set(int i) {
    set_bit(i, true);
  }
  constexpr void set(int i, bool v) {
    set_bit(i, v);
  }
  constexpr void clear(int i) {
    set_bit(i, false);
  }
  constexpr void invert(int i) {
    set_bit(i, !test(i));
  }
  constexpr void b_not() {
    emu_set_bits(~emu_bits());
  }

  /// Part select [hi:lo] (hi >= lo; Vitis' reversed selects with hi < lo are not emulated).
  ap_range_ref<W, S> range(int hi, int lo) {
    return ap_range_ref<W, S>(this, hi, lo);
  }
  ap_range_ref<W, S> range(int hi, int lo) const {
    return ap_range_ref<W, S>(const_cast<ap_int_base*>(this), hi, lo);
  }
  ap_range_ref<W, S> range() {
    return range(W - 1, 0);
  }
  ap_range_ref<W, S> range() const {
    return range(W - 1, 0);
  }
  template <int W2, bool S2, int W3, bool S3>
  ap_range_ref<W, S> range(const ap_int_base<W2, S2>& hi, const ap_int_base<W3, S3>& lo) {
    return range(hi.to_int(), lo.to_int());
  }
  template <int W2, bool S2, int W3, bool S3>
  ap_range_ref<W, S> range(const ap_int_base<W2, S2>& hi, const ap_int_base<W3, S3>& lo) const {
    return range(hi.to_int(), lo.to_int());
  }
  ap_range_ref<W, S> operator()(int hi, int lo) {
    return range(hi, lo);
  }
  ap_range_ref<W, S> operator()(int hi, int lo) const {
    return range(hi, lo);
  }
  template <int W2, bool S2, int W3, bool S3>
  ap_range_ref<W, S> operator()(const ap_int_base<W2, S2>& hi, const ap_int_base<W3, S3>& lo) {
    return range(hi.to_int(), lo.to_int());
  }
  template <int W2, bool S2, int W3, bool S3>
  ap_range_ref<W, S> operator()(const ap_int_base<W2, S2>& hi,
                                const ap_int_base<W3, S3>& lo) const {
    return range(hi.to_int(), lo.to_int());
  }

  // ---- Reductions and bit utilities -------------------------------------------------------------
  constexpr bool and_reduce() const {
    return (emu_bits() & ap_emu_detail::low_mask(W)) == ap_emu_detail::low_mask(W);
  }
  constexpr bool nand_reduce() const {
    return !and_reduce();
  }
  constexpr bool or_reduce() const {
    return v_ != 0;
  }
  constexpr bool nor_reduce() const {
    return v_ == 0;
  }
  bool xor_reduce() const {
    return __builtin_parityll(emu_bits() & ap_emu_detail::low_mask(W)) != 0;
  }
  bool xnor_reduce() const {
    return !xor_reduce();
  }
  /// Number of zeros above the most significant one (W when zero).
  int countLeadingZeros() const {
    const std::uint64_t u = emu_bits() & ap_emu_detail::low_mask(W);
    return u == 0 ? W : __builtin_clzll(u) - (64 - W);
  }
  /// Rotate left by n (0 <= n < W).
  ap_int_base& lrotate(int n) {
    assert(n >= 0 && n < W && "ap_int: rotate amount out of range");
    const std::uint64_t u = emu_bits() & ap_emu_detail::low_mask(W);
    const unsigned k = static_cast<unsigned>(n);
    emu_set_bits(k == 0 ? u : ((u << k) | (u >> (static_cast<unsigned>(W) - k))));
    return *this;
  }
  /// Rotate right by n (0 <= n < W).
  ap_int_base& rrotate(int n) {
    return lrotate(n == 0 ? 0 : W - n);
  }

  // ---- Unary and increment ----------------------------------------------------------------------
  constexpr bool operator!() const {
    return v_ == 0;
  }
  constexpr typename RType<W, S>::arg1 operator+() const {
    return ap_emu_detail::from_bits<typename RType<W, S>::arg1>(emu_bits());
  }
  /// -x has Vitis' type RType<1, false>::minus (W+1 bits, signed, for W >= 2).
  constexpr typename ap_emu_detail::ResultTypes<1, false, W, S>::Minus operator-() const {
    return ap_emu_detail::from_bits<typename ap_emu_detail::ResultTypes<1, false, W, S>::Minus>(
        std::uint64_t{0} - emu_bits());
  }
  constexpr typename RType<W, S>::arg1 operator~() const {
    return ap_emu_detail::from_bits<typename RType<W, S>::arg1>(~emu_bits());
  }
  constexpr ap_int_base& operator++() {
    emu_set_bits(emu_bits() + 1u);
    return *this;
  }
  constexpr ap_int_base& operator--() {
    emu_set_bits(emu_bits() - 1u);
    return *this;
  }
  constexpr typename RType<W, S>::arg1 operator++(int) {
    const typename RType<W, S>::arg1 old =
        ap_emu_detail::from_bits<typename RType<W, S>::arg1>(emu_bits());
    ++*this;
    return old;
  }
  constexpr typename RType<W, S>::arg1 operator--(int) {
    const typename RType<W, S>::arg1 old =
        ap_emu_detail::from_bits<typename RType<W, S>::arg1>(emu_bits());
    --*this;
    return old;
  }

  // ---- Compound assignment: compute, then wrap to W bits (Vitis `V op= op2.V`)
  // --------------------
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator+=(const T& op) {
    emu_set_bits(emu_bits() + ap_emu_detail::Operand<T>::get(op).emu_bits());
    return *this;
  }
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator-=(const T& op) {
    emu_set_bits(emu_bits() - ap_emu_detail::Operand<T>::get(op).emu_bits());
    return *this;
  }
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator*=(const T& op) {
    emu_set_bits(emu_bits() * ap_emu_detail::Operand<T>::get(op).emu_bits());
    return *this;
  }
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator&=(const T& op) {
    emu_set_bits(emu_bits() & ap_emu_detail::Operand<T>::get(op).emu_bits());
    return *this;
  }
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator|=(const T& op) {
    emu_set_bits(emu_bits() | ap_emu_detail::Operand<T>::get(op).emu_bits());
    return *this;
  }
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator^=(const T& op) {
    emu_set_bits(emu_bits() ^ ap_emu_detail::Operand<T>::get(op).emu_bits());
    return *this;
  }
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator/=(const T& op);
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator%=(const T& op);
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator<<=(const T& op);
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  constexpr ap_int_base& operator>>=(const T& op);

 private:
  static constexpr Storage wrap(std::uint64_t bits) {
    return static_cast<Storage>(ap_emu_detail::Wrap<W, S>::apply(bits));
  }

  Storage v_;
};

template <int W, bool S>
const int ap_int_base<W, S>::width;

/// Signed W-bit integer, two's complement, wraps on overflow.
template <int W>
class ap_int : public ap_int_base<W, true> {
 public:
  using Base = ap_int_base<W, true>;
  constexpr ap_int() : Base() {}
  /// From anything ap_int_base<W, true> is constructible from (integers, ap types, ap_fixed).
  template <typename T,
            typename std::enable_if<std::is_constructible<Base, const T&>::value, int>::type = 0>
  constexpr ap_int(const T& op) : Base(op) {}
};

/// Unsigned W-bit integer, wraps on overflow.
template <int W>
class ap_uint : public ap_int_base<W, false> {
 public:
  using Base = ap_int_base<W, false>;
  constexpr ap_uint() : Base() {}
  /// From anything ap_int_base<W, false> is constructible from (integers, ap types, ap_fixed).
  template <typename T,
            typename std::enable_if<std::is_constructible<Base, const T&>::value, int>::type = 0>
  constexpr ap_uint(const T& op) : Base(op) {}
};

/// Proxy for a part select x.range(hi, lo) / x(hi, lo): reads as an unsigned value, writes the
/// selected bits of x.
template <int W, bool S>
class ap_range_ref {
 public:
  ap_range_ref(ap_int_base<W, S>* ref, int hi, int lo) : ref_(ref), hi_(hi), lo_(lo) {
    assert(lo >= 0 && hi < W && hi >= lo && "ap_int: range(hi, lo) out of bounds");
  }
  ap_range_ref(const ap_range_ref&) = default;

  /// The selected bits, zero-extended (Vitis: ap_int_base<W, false>).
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

  /// Writes the low length() bits of v into the selected bits.
  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  ap_range_ref& operator=(const T& v) {
    set(ap_emu_detail::Operand<T>::get(v).emu_bits());
    return *this;
  }
  ap_range_ref& operator=(const ap_range_ref& v) {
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

  ap_int_base<W, S>* ref_;
  int hi_;
  int lo_;
};

/// Proxy for a bit select x[i]: reads as bool, writes bit i of x (any non-zero value sets it).
template <int W, bool S>
class ap_bit_ref {
 public:
  ap_bit_ref(ap_int_base<W, S>* ref, int index) : ref_(ref), index_(index) {
    assert(index >= 0 && index < W && "ap_int: bit index out of range");
  }
  ap_bit_ref(const ap_bit_ref&) = default;

  constexpr operator bool() const { return ref_->test(index_); }
  constexpr bool to_bool() const { return ref_->test(index_); }
  constexpr bool get() const { return ref_->test(index_); }
  constexpr bool operator~() const { return !ref_->test(index_); }
  constexpr int length() const { return 1; }

  template <typename T, ap_emu_detail::EnableOperand<T> = 0>
  ap_bit_ref& operator=(const T& v) {
    ref_->set_bit(index_, ap_emu_detail::Operand<T>::get(v).emu_bits() != 0);
    return *this;
  }
  ap_bit_ref& operator=(const ap_bit_ref& v) {
    ref_->set_bit(index_, v.to_bool());
    return *this;
  }

 private:
  ap_int_base<W, S>* ref_;
  int index_;
};

namespace ap_emu_detail {

template <int W, bool S>
struct Operand<ap_range_ref<W, S>, void> {
  static constexpr bool kIs = true;
  static constexpr bool kIsAp = true;
  using Type = ap_int_base<W, false>;
  static constexpr Type get(const ap_range_ref<W, S>& v) { return v.get(); }
};
template <int W, bool S>
struct Operand<ap_bit_ref<W, S>, void> {
  static constexpr bool kIs = true;
  static constexpr bool kIsAp = true;
  using Type = ap_int_base<1, false>;
  static constexpr Type get(const ap_bit_ref<W, S>& v) { return Type(v.to_bool()); }
};

/// |x| of a value held as a 64-bit pattern (exact for every W <= 64 value).
template <int W, bool S>
constexpr std::uint64_t magnitude(const ap_int_base<W, S>& x) {
  return (S && x.to_int64() < 0) ? std::uint64_t{0} - x.emu_bits() : x.emu_bits();
}

template <int W1, bool S1, int W2, bool S2>
constexpr typename ResultTypes<W1, S1, W2, S2>::Div divide(const ap_int_base<W1, S1>& a,
                                                           const ap_int_base<W2, S2>& b) {
  using R = typename ResultTypes<W1, S1, W2, S2>::Div;
  assert(!b.iszero() && "ap_int: division by zero");
  if (b.iszero()) return R();
  const bool neg = a.sign() != b.sign();
  const std::uint64_t q = magnitude(a) / magnitude(b);
  return from_bits<R>(neg ? std::uint64_t{0} - q : q);
}

template <int W1, bool S1, int W2, bool S2>
constexpr typename ResultTypes<W1, S1, W2, S2>::Mod modulo(const ap_int_base<W1, S1>& a,
                                                           const ap_int_base<W2, S2>& b) {
  using R = typename ResultTypes<W1, S1, W2, S2>::Mod;
  assert(!b.iszero() && "ap_int: modulo by zero");
  if (b.iszero()) return R();
  const std::uint64_t r = magnitude(a) % magnitude(b);
  return from_bits<R>(a.sign() ? std::uint64_t{0} - r : r);
}

/// Vitis (ap_private) equality. Different widths, or the same signedness, or both 64 bits wide:
/// bit patterns compared after extension to max(W1, W2, 32) bits (C-like). The same width below
/// 64 with mixed signedness: by value, so ap_int<32>(-1) != ap_uint<32>(0xFFFFFFFF) (ap_private
/// compares the sign-extended and the zero-extended word; Xilinx's header is the oracle).
template <int W1, bool S1, int W2, bool S2>
constexpr bool equal(const ap_int_base<W1, S1>& a, const ap_int_base<W2, S2>& b) {
  return (W1 == W2 && S1 != S2 && W1 < 64)
             ? a.to_int64() == b.to_int64()
             : ((a.emu_bits() ^ b.emu_bits()) & low_mask(max_int(max_int(W1, W2), 32))) == 0;
}

/// Vitis (ap_private) a < b. Same signedness: by value. Mixed signedness: by value when both are
/// narrower than 32 bits or the unsigned one is narrower than the signed one; otherwise the signed
/// operand is compared as unsigned (like C), so a negative value is larger than any unsigned one.
template <int W1, bool S1, int W2, bool S2>
constexpr bool less(const ap_int_base<W1, S1>& a, const ap_int_base<W2, S2>& b) {
  if (S1 == S2) return S1 ? a.to_int64() < b.to_int64() : a.emu_bits() < b.emu_bits();
  if (W1 < 32 && W2 < 32) return a.to_int64() < b.to_int64();
  if (S1) {
    if (W2 >= W1) return a.to_int64() < 0 ? false : a.emu_bits() < b.emu_bits();
    return a.to_int64() < b.to_int64();
  }
  if (W1 >= W2) return b.to_int64() < 0 ? true : a.emu_bits() < b.emu_bits();
  return a.to_int64() < b.to_int64();
}

/// x << k for a shift amount k >= 0 (k >= W gives 0).
template <int W, bool S>
constexpr typename Factory<W, S>::Type shift_left(const ap_int_base<W, S>& x, std::uint64_t k) {
  return from_bits<typename Factory<W, S>::Type>(k >= 64 ? 0 : x.emu_bits() << k);
}

/// x >> k for k >= 0: arithmetic for signed x, logical for unsigned x.
template <int W, bool S>
constexpr typename Factory<W, S>::Type shift_right(const ap_int_base<W, S>& x, std::uint64_t k) {
  if (S) {
    const std::int64_t v = x.to_int64() >> (k >= 63 ? 63u : static_cast<unsigned>(k));
    return from_bits<typename Factory<W, S>::Type>(static_cast<std::uint64_t>(v));
  }
  return from_bits<typename Factory<W, S>::Type>(k >= 64 ? 0 : x.emu_bits() >> k);
}

/// Shift by an ap amount: a negative signed amount shifts the other way (Vitis).
template <bool kLeft, int W, bool S, int W2, bool S2>
constexpr typename Factory<W, S>::Type shift(const ap_int_base<W, S>& x,
                                             const ap_int_base<W2, S2>& amount) {
  const bool reverse = amount.sign();
  const std::uint64_t k = magnitude(amount);
  return (kLeft != reverse) ? shift_left(x, k) : shift_right(x, k);
}

}  // namespace ap_emu_detail

// ---- Binary operators (Vitis result widths; any mix of ap types and built-in integers) ----------

#define LDC_EMU_BINARY_OP(Op, Kind)                                                               \
  template <typename A, typename B, ap_emu_detail::EnableBinary<A, B> = 0>                        \
  constexpr typename ap_emu_detail::BinaryTypes<A, B>::Kind operator Op(const A& a, const B& b) { \
    return ap_emu_detail::from_bits<typename ap_emu_detail::BinaryTypes<A, B>::Kind>(             \
        ap_emu_detail::Operand<A>::get(a)                                                         \
            .emu_bits() Op ap_emu_detail::Operand<B>::get(b)                                      \
            .emu_bits());                                                                         \
  }
LDC_EMU_BINARY_OP(+, Plus)
LDC_EMU_BINARY_OP(-, Minus)
LDC_EMU_BINARY_OP(*, Mult)
LDC_EMU_BINARY_OP(&, Logic)
LDC_EMU_BINARY_OP(|, Logic)
LDC_EMU_BINARY_OP(^, Logic)
#undef LDC_EMU_BINARY_OP

template <typename A, typename B, ap_emu_detail::EnableBinary<A, B> = 0>
constexpr auto operator/(const A& a, const B& b)
    -> decltype(ap_emu_detail::divide(ap_emu_detail::Operand<A>::get(a),
                                      ap_emu_detail::Operand<B>::get(b))) {
  return ap_emu_detail::divide(ap_emu_detail::Operand<A>::get(a),
                               ap_emu_detail::Operand<B>::get(b));
}
template <typename A, typename B, ap_emu_detail::EnableBinary<A, B> = 0>
constexpr auto operator%(const A& a, const B& b)
    -> decltype(ap_emu_detail::modulo(ap_emu_detail::Operand<A>::get(a),
                                      ap_emu_detail::Operand<B>::get(b))) {
  return ap_emu_detail::modulo(ap_emu_detail::Operand<A>::get(a),
                               ap_emu_detail::Operand<B>::get(b));
}

/// x << n and x >> n keep x's type (bits shifted past W are lost); a negative n shifts the other
/// way.
template <typename A, typename B, ap_emu_detail::EnableShift<A, B> = 0>
constexpr auto operator<<(const A& a, const B& b)
    -> decltype(ap_emu_detail::shift<true>(ap_emu_detail::Operand<A>::get(a),
                                           ap_emu_detail::Operand<B>::get(b))) {
  return ap_emu_detail::shift<true>(ap_emu_detail::Operand<A>::get(a),
                                    ap_emu_detail::Operand<B>::get(b));
}
template <typename A, typename B, ap_emu_detail::EnableShift<A, B> = 0>
constexpr auto operator>>(const A& a, const B& b)
    -> decltype(ap_emu_detail::shift<false>(ap_emu_detail::Operand<A>::get(a),
                                            ap_emu_detail::Operand<B>::get(b))) {
  return ap_emu_detail::shift<false>(ap_emu_detail::Operand<A>::get(a),
                                     ap_emu_detail::Operand<B>::get(b));
}

template <typename A, typename B, ap_emu_detail::EnableBinary<A, B> = 0>
constexpr bool operator==(const A& a, const B& b) {
  return ap_emu_detail::equal(ap_emu_detail::Operand<A>::get(a), ap_emu_detail::Operand<B>::get(b));
}
template <typename A, typename B, ap_emu_detail::EnableBinary<A, B> = 0>
constexpr bool operator!=(const A& a, const B& b) {
  return !ap_emu_detail::equal(ap_emu_detail::Operand<A>::get(a),
                               ap_emu_detail::Operand<B>::get(b));
}
template <typename A, typename B, ap_emu_detail::EnableBinary<A, B> = 0>
constexpr bool operator<(const A& a, const B& b) {
  return ap_emu_detail::less(ap_emu_detail::Operand<A>::get(a), ap_emu_detail::Operand<B>::get(b));
}
template <typename A, typename B, ap_emu_detail::EnableBinary<A, B> = 0>
constexpr bool operator>(const A& a, const B& b) {
  return ap_emu_detail::less(ap_emu_detail::Operand<B>::get(b), ap_emu_detail::Operand<A>::get(a));
}
template <typename A, typename B, ap_emu_detail::EnableBinary<A, B> = 0>
constexpr bool operator<=(const A& a, const B& b) {
  return !ap_emu_detail::less(ap_emu_detail::Operand<B>::get(b), ap_emu_detail::Operand<A>::get(a));
}
template <typename A, typename B, ap_emu_detail::EnableBinary<A, B> = 0>
constexpr bool operator>=(const A& a, const B& b) {
  return !ap_emu_detail::less(ap_emu_detail::Operand<A>::get(a), ap_emu_detail::Operand<B>::get(b));
}

template <int W, bool S>
template <typename T, ap_emu_detail::EnableOperand<T>>
constexpr ap_int_base<W, S>& ap_int_base<W, S>::operator/=(const T& op) {
  emu_set_bits(ap_emu_detail::divide(*this, ap_emu_detail::Operand<T>::get(op)).emu_bits());
  return *this;
}
template <int W, bool S>
template <typename T, ap_emu_detail::EnableOperand<T>>
constexpr ap_int_base<W, S>& ap_int_base<W, S>::operator%=(const T& op) {
  emu_set_bits(ap_emu_detail::modulo(*this, ap_emu_detail::Operand<T>::get(op)).emu_bits());
  return *this;
}
template <int W, bool S>
template <typename T, ap_emu_detail::EnableOperand<T>>
constexpr ap_int_base<W, S>& ap_int_base<W, S>::operator<<=(const T& op) {
  emu_set_bits(ap_emu_detail::shift<true>(*this, ap_emu_detail::Operand<T>::get(op)).emu_bits());
  return *this;
}
template <int W, bool S>
template <typename T, ap_emu_detail::EnableOperand<T>>
constexpr ap_int_base<W, S>& ap_int_base<W, S>::operator>>=(const T& op) {
  emu_set_bits(ap_emu_detail::shift<false>(*this, ap_emu_detail::Operand<T>::get(op)).emu_bits());
  return *this;
}

/// Prints the value in decimal (Vitis prints decimal unless the stream is in hex/oct mode).
template <int W, bool S>
std::ostream& operator<<(std::ostream& os, const ap_int_base<W, S>& x) {
  if (S) return os << x.to_int64();
  return os << x.to_uint64();
}
template <int W, bool S>
std::ostream& operator<<(std::ostream& os, const ap_range_ref<W, S>& x) {
  return os << x.to_uint64();
}

#endif  // LDC_EMU_AP_INT_H

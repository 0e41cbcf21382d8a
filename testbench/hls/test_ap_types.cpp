// SPDX-License-Identifier: Apache-2.0
// Conformance tests of the ap_int/ap_fixed/hls::stream/ap_axiu stand-ins against hard-coded bit
// patterns. In the -DLDC_VENDOR_HLS_INCLUDE build the ap_int/ap_fixed tests run against Xilinx's
// own headers (the oracle the emulation must match); the emulation-only ones are compiled out.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "ap_axi_sdata.h"
#include "ap_fixed.h"
#include "ap_int.h"
#include "hls_stream.h"

namespace {

// Raw bits of an ap_fixed, read the portable way (x.range() gives the raw W-bit pattern).
template <typename T>
std::uint64_t raw(const T& x) {
  return x.range().to_uint64();
}

// An ap_fixed with the given raw bits, set the portable way (x.range() = bits).
template <typename T>
T from_raw(std::uint64_t bits) {
  T x;
  x.range() = bits;
  return x;
}

// ------------------------------------------------------------------------------------------------
// ap_int / ap_uint
// ------------------------------------------------------------------------------------------------

TEST(ApInt, UnsignedConstructionWraps) {
  EXPECT_EQ(ap_uint<8>(0x1FF).to_uint(), 0b1111'1111u);
  EXPECT_EQ(ap_uint<8>(256).to_uint(), 0u);
  EXPECT_EQ(ap_uint<8>(-1).to_uint(), 0b1111'1111u);
  EXPECT_EQ(ap_uint<4>(ap_uint<8>(0xAB)).to_uint(), 0b1011u);
  // Signed source: sign-extend, then truncate.
  EXPECT_EQ(ap_uint<12>(ap_int<8>(-2)).to_uint(), 0b1111'1111'1110u);
  EXPECT_EQ(ap_uint<1>(2).to_uint(), 0u);
  EXPECT_EQ(ap_uint<1>(3).to_uint(), 1u);
  EXPECT_EQ(ap_uint<64>(-1).to_uint64(), 0xFFFF'FFFF'FFFF'FFFFull);
  EXPECT_EQ(ap_uint<33>(-1LL).to_uint64(), 0x1'FFFF'FFFFull);
#ifndef LDC_VENDOR_HLS
  // Emulation only: a default-constructed value is 0 here; Xilinx's header leaves it undefined
  // (as Vitis does), so the core never reads one -- the vendor build would differ if it did.
  EXPECT_EQ(ap_uint<8>().to_uint(), 0u);
#endif
}

TEST(ApInt, SignedConstructionWraps) {
  EXPECT_EQ(ap_int<8>(128).to_int(), -128);
  EXPECT_EQ(ap_int<8>(255).to_int(), -1);
  EXPECT_EQ(ap_int<8>(0x17F).to_int(), 127);
  EXPECT_EQ(ap_int<4>(ap_uint<8>(0x0F)).to_int(), -1);
  EXPECT_EQ(ap_int<4>(8).to_int(), -8);
  EXPECT_EQ(ap_int<4>(7).to_int(), 7);
  EXPECT_EQ(ap_int<1>(1).to_int(), -1);
  EXPECT_EQ(ap_int<64>(0xFFFF'FFFF'FFFF'FFFFull).to_int64(), -1);
  EXPECT_EQ(ap_int<64>(0x8000'0000'0000'0000ull).to_int64(), std::numeric_limits<long long>::min());
  // Raw bits of a negative value.
  EXPECT_EQ(ap_int<8>(-128).range().to_uint(), 0b1000'0000u);
  EXPECT_EQ(ap_int<8>(-1).range(7, 0).to_uint(), 0b1111'1111u);
  EXPECT_EQ(ap_int<12>(ap_int<8>(-3)).to_int(), -3);
}

TEST(ApInt, ResultWidthsFollowVitis) {
  const ap_uint<8> u8 = 200;
  const ap_int<8> s8 = -100;
  const ap_uint<4> u4 = 9;
  const ap_int<4> s4 = -3;
  static_assert(std::is_same<decltype(u8 + u8), ap_uint<9>>::value, "u8 + u8");
  static_assert(std::is_same<decltype(s8 + u8), ap_int<10>>::value, "s8 + u8");
  static_assert(std::is_same<decltype(u8 - u8), ap_int<9>>::value, "u8 - u8 is signed");
  static_assert(std::is_same<decltype(u8 * u4), ap_uint<12>>::value, "u8 * u4");
  static_assert(std::is_same<decltype(s8 * u4), ap_int<12>>::value, "s8 * u4");
  static_assert(std::is_same<decltype(u8 / s4), ap_int<9>>::value, "u8 / s4");
  static_assert(std::is_same<decltype(u8 / u4), ap_uint<8>>::value, "u8 / u4");
  static_assert(std::is_same<decltype(u8 % u4), ap_uint<4>>::value, "u8 % u4");
  static_assert(std::is_same<decltype(s8 % u4), ap_int<5>>::value, "s8 % u4");
  static_assert(std::is_same<decltype(u8 & s4), ap_int<9>>::value, "u8 & s4");
  static_assert(std::is_same<decltype(u8 | u4), ap_uint<8>>::value, "u8 | u4");
  static_assert(std::is_same<decltype(u8 + 1), ap_int<33>>::value, "u8 + int");
  static_assert(std::is_same<decltype(u8 + 1u), ap_uint<33>>::value, "u8 + unsigned");
  static_assert(std::is_same<decltype(-u8), ap_int<9>>::value, "-u8");
  static_assert(std::is_same<decltype(~s8), ap_int<8>>::value, "~s8");
  static_assert(std::is_same<decltype(u8 << 3), ap_uint<8>>::value, "shift keeps the type");
  static_assert(std::is_same<decltype(s8 >> u4), ap_int<8>>::value, "shift keeps the type");
  EXPECT_EQ((u8 + u8).length(), 9);
  EXPECT_EQ((s8 * u4).length(), 12);
  EXPECT_EQ((u8 - u8).length(), 9);
  EXPECT_EQ(u8.length(), 8);
}

TEST(ApInt, ArithmeticValues) {
  EXPECT_EQ((ap_uint<8>(200) + ap_uint<8>(100)).to_uint(), 0b1'0010'1100u);  // 300
  EXPECT_EQ((ap_uint<8>(3) - ap_uint<8>(5)).to_int(), -2);
  EXPECT_EQ((ap_uint<8>(3) - ap_uint<8>(5)).range().to_uint(), 0b1'1111'1110u);
  EXPECT_EQ((ap_int<8>(-128) * ap_int<8>(-128)).to_int(), 16384);
  EXPECT_EQ((ap_uint<8>(255) * ap_uint<8>(255)).to_uint(), 65025u);
  EXPECT_EQ((ap_int<8>(-128) - ap_int<8>(127)).to_int(), -255);
  // Division truncates towards zero; the remainder takes the dividend's sign.
  EXPECT_EQ((ap_int<8>(-7) / ap_int<8>(2)).to_int(), -3);
  EXPECT_EQ((ap_int<8>(-7) % ap_int<8>(2)).to_int(), -1);
  EXPECT_EQ((ap_int<8>(7) % ap_int<8>(-2)).to_int(), 1);
  EXPECT_EQ((ap_uint<8>(200) / ap_int<8>(-3)).to_int(), -66);
  EXPECT_EQ((ap_int<8>(-128) / ap_int<8>(-1)).to_int(), 128);  // 9-bit result holds +128
  EXPECT_EQ((ap_uint<8>(0b1100'1010) & ap_uint<8>(0b1010'0110)).to_uint(), 0b1000'0010u);
  EXPECT_EQ((ap_uint<8>(0b1100'1010) | ap_uint<8>(0b1010'0110)).to_uint(), 0b1110'1110u);
  EXPECT_EQ((ap_uint<8>(0b1100'1010) ^ ap_uint<8>(0b1010'0110)).to_uint(), 0b0110'1100u);
  EXPECT_EQ((~ap_uint<8>(0b1100'1010)).to_uint(), 0b0011'0101u);
  EXPECT_EQ((-ap_uint<8>(255)).to_int(), -255);
  EXPECT_EQ((-ap_int<8>(-128)).to_int(), 128);
}

#ifndef LDC_VENDOR_HLS
// Emulation only (hls/emu/README.md): results are capped at 64 bits, where Vitis grows them.
TEST(ApInt, EmuResultWidthsCappedAt64) {
  static_assert(std::is_same<decltype(ap_uint<40>() * ap_uint<40>()), ap_uint<64>>::value, "cap");
  static_assert(std::is_same<decltype(ap_uint<64>() + ap_int<64>()), ap_int<64>>::value, "cap");
  EXPECT_EQ((ap_uint<64>(0xFFFF'FFFF'FFFF'FFFFull) + ap_uint<64>(1)).to_uint64(), 0u);
  // 40 ones times 2^28 needs 68 bits; the capped product keeps the low 64.
  EXPECT_EQ((ap_uint<40>(0xFF'FFFF'FFFFull) * ap_uint<40>(0x1000'0000ull)).to_uint64(),
            0xFFFF'FFFF'F000'0000ull);
}
#endif

TEST(ApInt, CompoundAssignmentWrapsToOwnWidth) {
  ap_uint<8> x = 250;
  x += 10;
  EXPECT_EQ(x.to_uint(), 4u);
  x -= 5;
  EXPECT_EQ(x.to_uint(), 255u);
  x *= 2;
  EXPECT_EQ(x.to_uint(), 0b1111'1110u);
  x /= 3;
  EXPECT_EQ(x.to_uint(), 84u);
  x %= 10;
  EXPECT_EQ(x.to_uint(), 4u);
  x |= ap_uint<4>(0b1010);
  EXPECT_EQ(x.to_uint(), 0b1110u);
  x &= 0b0110;
  EXPECT_EQ(x.to_uint(), 0b0110u);
  x ^= 0xFF;
  EXPECT_EQ(x.to_uint(), 0b1111'1001u);
  x <<= 4;
  EXPECT_EQ(x.to_uint(), 0b1001'0000u);
  x >>= 2;
  EXPECT_EQ(x.to_uint(), 0b0010'0100u);

  ap_int<8> y = 127;
  ++y;
  EXPECT_EQ(y.to_int(), -128);
  const ap_int<8> old = y--;
  EXPECT_EQ(old.to_int(), -128);
  EXPECT_EQ(y.to_int(), 127);
  y += -255;
  EXPECT_EQ(y.to_int(), -128);
}

TEST(ApInt, ShiftsKeepWidth) {
  const ap_uint<8> x = 0b1001'0110;
  EXPECT_EQ((x << 2).to_uint(), 0b0101'1000u);
  EXPECT_EQ((x >> 3).to_uint(), 0b0001'0010u);
  EXPECT_EQ((x << ap_uint<3>(2)).to_uint(), 0b0101'1000u);
  EXPECT_EQ((x >> ap_uint<3>(3)).to_uint(), 0b0001'0010u);
  EXPECT_EQ((x << 8).to_uint(), 0u);
  EXPECT_EQ((x << 70).to_uint(), 0u);
  EXPECT_EQ((x >> 70).to_uint(), 0u);
  // A negative shift amount shifts the other way (Vitis).
  EXPECT_EQ((x << -2).to_uint(), 0b0010'0101u);
  EXPECT_EQ((x >> ap_int<4>(-1)).to_uint(), 0b0010'1100u);
  // Widen first to keep the bits.
  EXPECT_EQ((ap_uint<16>(x) << 4).to_uint(), 0b1001'0110'0000u);
}

TEST(ApInt, ArithmeticShiftRightOfNegative) {
  EXPECT_EQ((ap_int<8>(-128) >> 1).range().to_uint(), 0b1100'0000u);
  EXPECT_EQ((ap_int<8>(-1) >> 7).to_int(), -1);
  EXPECT_EQ((ap_int<8>(-5) >> 1).to_int(), -3);  // floor
  EXPECT_EQ((ap_int<8>(-128) >> 100).to_int(), -1);
  EXPECT_EQ((ap_int<12>(-2048) >> 4).to_int(), -128);
  EXPECT_EQ((ap_int<64>(std::numeric_limits<long long>::min()) >> 63).to_int64(), -1);
  // Unsigned: logical.
  EXPECT_EQ((ap_uint<8>(0b1000'0000) >> 1).to_uint(), 0b0100'0000u);
  // Left shift of a negative value wraps in W bits.
  EXPECT_EQ((ap_int<8>(-3) << 6).range().to_uint(), 0b0100'0000u);
}

TEST(ApInt, MixedSignednessComparisonsFollowApPrivate) {
  // Both narrower than 32 bits: compared by value (like C integer promotion to int).
  EXPECT_TRUE(ap_int<8>(-1) < ap_uint<8>(1));
  EXPECT_FALSE(ap_int<8>(-1) == ap_uint<8>(255));
  // 32 bits or wider with the unsigned side at least as wide: ordered as unsigned, like C.
  EXPECT_FALSE(ap_int<32>(-1) < ap_uint<32>(1));
  EXPECT_FALSE(ap_int<8>(-1) < 1u);
  // Equality of all-ones patterns (Xilinx's ap_int.h is the oracle): different widths compare
  // the bits after extension to max(W1, W2, 32), like C ...
  EXPECT_TRUE(ap_int<8>(-1) == ap_uint<32>(0xFFFF'FFFFu));
  EXPECT_TRUE(ap_int<32>(-1) == ap_uint<40>(0xFF'FFFF'FFFFull));
  EXPECT_TRUE(ap_int<40>(-1) == ap_uint<64>(0xFFFF'FFFF'FFFF'FFFFull));
  EXPECT_FALSE(ap_int<40>(-1) == ap_uint<32>(0xFFFF'FFFFu));
  // ... but the same width below 64 with mixed signedness compares values (not C-like) ...
  EXPECT_FALSE(ap_int<32>(-1) == ap_uint<32>(0xFFFF'FFFFu));
  EXPECT_TRUE(ap_int<32>(-1) != ap_uint<32>(0xFFFF'FFFFu));
  EXPECT_FALSE(ap_uint<40>(0xFF'FFFF'FFFFull) == ap_int<40>(-1));
  EXPECT_FALSE(ap_int<32>(-1) == 0xFFFF'FFFFu);  // unsigned int counts as ap_uint<32>
  // ... and at 64 bits the bits again.
  EXPECT_TRUE(ap_int<64>(-1) == ap_uint<64>(0xFFFF'FFFF'FFFF'FFFFull));
  // The unsigned side narrower than the signed side: by value.
  EXPECT_TRUE(ap_int<40>(-1) < ap_uint<16>(5));
  EXPECT_TRUE(ap_uint<8>(1) > -1);
  // Same signedness: by value.
  EXPECT_TRUE(ap_int<8>(-5) < ap_int<16>(-4));
  EXPECT_TRUE(ap_uint<8>(200) >= ap_uint<16>(200));
  EXPECT_TRUE(ap_uint<8>(200) != ap_uint<16>(201));
  EXPECT_TRUE(ap_int<8>(-2) <= -2);
}

TEST(ApInt, MixedOpsWithBuiltinIntegers) {
  const ap_uint<8> u = 200;
  EXPECT_EQ((u + 100).to_int(), 300);
  EXPECT_EQ((1000 - u).to_int(), 800);
  EXPECT_EQ((ap_int<8>(-3) * 2u).to_int64(), -6);
  EXPECT_EQ((u * -1).to_int(), -200);
  EXPECT_TRUE(u == 200);
  EXPECT_TRUE(200 == u);
  EXPECT_TRUE(u > 199L);
  // Implicit conversion to a built-in integer lets ap types index arrays.
  const int table[4] = {10, 20, 30, 40};
  const ap_uint<2> idx = 2;
  EXPECT_EQ(table[idx], 30);
  const std::vector<int> v = {1, 2, 3};
  EXPECT_EQ(v[ap_uint<2>(1)], 2);
  EXPECT_EQ(ap_int<8>(-7).to_int(), -7);
  EXPECT_EQ(ap_int<8>(-7).to_long(), -7L);
  EXPECT_EQ(ap_int<8>(-7).to_int64(), -7LL);
  EXPECT_EQ(ap_int<8>(-7).to_uint(), 0xFFFF'FFF9u);
  EXPECT_EQ(ap_int<8>(-7).to_uint64(), 0xFFFF'FFFF'FFFF'FFF9ull);
  EXPECT_EQ(ap_uint<36>(0xF'FFFF'FFFFull).to_uint64(), 0xF'FFFF'FFFFull);
}

TEST(ApInt, BitReadWrite) {
  ap_uint<8> x = 0b1010'0101;
  EXPECT_TRUE(x[0]);
  EXPECT_FALSE(x[1]);
  EXPECT_TRUE(x[7]);
  x[1] = 1;
  EXPECT_EQ(x.to_uint(), 0b1010'0111u);
  x[7] = false;
  EXPECT_EQ(x.to_uint(), 0b0010'0111u);
  x[6] = x[0];
  EXPECT_EQ(x.to_uint(), 0b0110'0111u);
  x[0] = 2;  // any non-zero value sets the bit
  EXPECT_EQ(x.to_uint(), 0b0110'0111u);
  x[ap_uint<3>(5)] = 0;
  EXPECT_EQ(x.to_uint(), 0b0100'0111u);
  x.set(3);
  x.clear(0);
  x.invert(7);
  EXPECT_EQ(x.to_uint(), 0b1100'1110u);
  const ap_uint<8> c = x;
  EXPECT_TRUE(c[7]);
  EXPECT_FALSE(c[0]);
  ap_int<8> y = 0;
  y[7] = 1;
  EXPECT_EQ(y.to_int(), -128);
  EXPECT_TRUE(~ap_uint<8>(0)[3]);  // ~ of a bit select is the inverted bit
}

TEST(ApInt, RangeReadWrite) {
  ap_uint<16> x = 0xABCD;
  EXPECT_EQ(x.range(11, 4).to_uint(), 0xBCu);
  EXPECT_EQ(x(15, 12).to_uint(), 0xAu);
  EXPECT_EQ(x.range(11, 4).length(), 8);
  x.range(7, 0) = 0x12;
  EXPECT_EQ(x.to_uint(), 0xAB12u);
  x.range(15, 8) = 0x1FF;  // only the low 8 bits are written
  EXPECT_EQ(x.to_uint(), 0xFF12u);
  x(3, 0) = ap_uint<4>(0b0110);
  EXPECT_EQ(x.to_uint(), 0xFF16u);
  EXPECT_EQ(x.range().to_uint(), 0xFF16u);
  const ap_uint<8> hi = x.range(15, 8);
  EXPECT_EQ(hi.to_uint(), 0xFFu);
  x.range(15, 8) = x.range(7, 0);
  EXPECT_EQ(x.to_uint(), 0x1616u);
  // A part select reads unsigned (zero-extended).
  const ap_int<8> neg = -16;
  EXPECT_EQ(neg.range(7, 4).to_int(), 0b1111);
  ap_int<8> y = 0;
  y.range(7, 4) = 0xF;
  EXPECT_EQ(y.to_int(), -16);
  EXPECT_EQ(y.range().to_uint(), 0b1111'0000u);
  // Arithmetic on a part select treats it as an unsigned value of the parent's width.
  EXPECT_EQ((x.range(3, 0) + 1).to_uint(), 7u);
  EXPECT_TRUE(x.range(3, 0) == 6);
  ap_uint<64> w = 0;
  w.range(63, 32) = 0xDEAD'BEEFu;
  EXPECT_EQ(w.to_uint64(), 0xDEAD'BEEF'0000'0000ull);
  EXPECT_EQ(w.range(63, 0).to_uint64(), 0xDEAD'BEEF'0000'0000ull);
}

TEST(ApInt, ReductionsAndUtilities) {
  EXPECT_TRUE(ap_uint<4>(0b1111).and_reduce());
  EXPECT_FALSE(ap_uint<4>(0b1110).and_reduce());
  EXPECT_TRUE(ap_int<4>(-1).and_reduce());
  EXPECT_TRUE(ap_uint<4>(0b0100).or_reduce());
  EXPECT_TRUE(ap_uint<4>(0b0111).xor_reduce());
  EXPECT_FALSE(ap_uint<4>(0b0110).xor_reduce());
  EXPECT_EQ(ap_uint<12>(0b0000'0101'0000).countLeadingZeros(), 5);
  EXPECT_EQ(ap_uint<12>(0).countLeadingZeros(), 12);
  ap_uint<8> r = 0b1000'0001;
  r.lrotate(1);
  EXPECT_EQ(r.to_uint(), 0b0000'0011u);
  r.rrotate(2);
  EXPECT_EQ(r.to_uint(), 0b1100'0000u);
  EXPECT_TRUE(ap_int<8>(-1).sign());
  EXPECT_FALSE(ap_uint<8>(255).sign());
}

// ------------------------------------------------------------------------------------------------
// ap_fixed / ap_ufixed: quantization. Destination ap_fixed<8, 4> (Q4.4, LSB 1/16); sources are
// ap_fixed<12, 4> (F = 8, i.e. 16 source codes per destination LSB) and the equivalent doubles.
// Each row: source value in destination LSBs, expected raw bits per mode.
// ------------------------------------------------------------------------------------------------

struct QuantRow {
  const char* name;
  int src_sixteenths;  // source value * 256, i.e. in 1/16 of a destination LSB
  std::uint64_t trn, trn_zero, rnd, rnd_zero, rnd_min_inf, rnd_inf, rnd_conv;
};

// Ties: +2.5 and +3.5 LSB (round-to-even goes down resp. up), their negatives; +-0.5 LSB ties
// around zero; plus non-ties and exact values.
const QuantRow kQuantRows[] = {
    //                      TRN          TRN_ZERO     RND          RND_ZERO     RND_MIN_INF  RND_INF
    //                      RND_CONV
    {"+2.5 LSB (tie)", 40, 0b0000'0010, 0b0000'0010, 0b0000'0011, 0b0000'0010, 0b0000'0010,
     0b0000'0011, 0b0000'0010},
    {"+3.5 LSB (tie)", 56, 0b0000'0011, 0b0000'0011, 0b0000'0100, 0b0000'0011, 0b0000'0011,
     0b0000'0100, 0b0000'0100},
    {"-2.5 LSB (tie)", -40, 0b1111'1101, 0b1111'1110, 0b1111'1110, 0b1111'1110, 0b1111'1101,
     0b1111'1101, 0b1111'1110},
    {"-3.5 LSB (tie)", -56, 0b1111'1100, 0b1111'1101, 0b1111'1101, 0b1111'1101, 0b1111'1100,
     0b1111'1100, 0b1111'1100},
    {"+0.5 LSB (tie)", 8, 0b0000'0000, 0b0000'0000, 0b0000'0001, 0b0000'0000, 0b0000'0000,
     0b0000'0001, 0b0000'0000},
    {"-0.5 LSB (tie)", -8, 0b1111'1111, 0b0000'0000, 0b0000'0000, 0b0000'0000, 0b1111'1111,
     0b1111'1111, 0b0000'0000},
    {"+1.5 LSB (tie)", 24, 0b0000'0001, 0b0000'0001, 0b0000'0010, 0b0000'0001, 0b0000'0001,
     0b0000'0010, 0b0000'0010},
    {"-1.5 LSB (tie)", -24, 0b1111'1110, 0b1111'1111, 0b1111'1111, 0b1111'1111, 0b1111'1110,
     0b1111'1110, 0b1111'1110},
    {"+2.25 LSB", 36, 0b0000'0010, 0b0000'0010, 0b0000'0010, 0b0000'0010, 0b0000'0010, 0b0000'0010,
     0b0000'0010},
    {"+2.75 LSB", 44, 0b0000'0010, 0b0000'0010, 0b0000'0011, 0b0000'0011, 0b0000'0011, 0b0000'0011,
     0b0000'0011},
    {"-2.25 LSB", -36, 0b1111'1101, 0b1111'1110, 0b1111'1110, 0b1111'1110, 0b1111'1110, 0b1111'1110,
     0b1111'1110},
    {"-2.75 LSB", -44, 0b1111'1101, 0b1111'1110, 0b1111'1101, 0b1111'1101, 0b1111'1101, 0b1111'1101,
     0b1111'1101},
    {"-1/16 LSB", -1, 0b1111'1111, 0b0000'0000, 0b0000'0000, 0b0000'0000, 0b0000'0000, 0b0000'0000,
     0b0000'0000},
    {"-1 LSB (exact)", -16, 0b1111'1111, 0b1111'1111, 0b1111'1111, 0b1111'1111, 0b1111'1111,
     0b1111'1111, 0b1111'1111},
    {"+1 LSB (exact)", 16, 0b0000'0001, 0b0000'0001, 0b0000'0001, 0b0000'0001, 0b0000'0001,
     0b0000'0001, 0b0000'0001},
    {"0", 0, 0, 0, 0, 0, 0, 0, 0},
};

template <ap_q_mode Q>
void check_quant_mode(std::uint64_t QuantRow::*expected) {
  for (const QuantRow& row : kQuantRows) {
    // From another fixed-point format.
    const auto src = from_raw<ap_fixed<12, 4>>(static_cast<std::uint64_t>(row.src_sixteenths));
    const ap_fixed<8, 4, Q, AP_WRAP> from_fixed = src;
    EXPECT_EQ(raw(from_fixed), row.*expected) << row.name << " from ap_fixed<12,4>";
    // From the same value as a double.
    const ap_fixed<8, 4, Q, AP_WRAP> from_double = row.src_sixteenths / 256.0;
    EXPECT_EQ(raw(from_double), row.*expected) << row.name << " from double";
    // Assignment quantizes exactly like construction.
    ap_fixed<8, 4, Q, AP_WRAP> assigned;
    assigned = src;
    EXPECT_EQ(raw(assigned), row.*expected) << row.name << " by assignment";
  }
}

TEST(ApFixed, QuantizeTrn) {
  check_quant_mode<AP_TRN>(&QuantRow::trn);
}
TEST(ApFixed, QuantizeTrnZero) {
  check_quant_mode<AP_TRN_ZERO>(&QuantRow::trn_zero);
}
TEST(ApFixed, QuantizeRnd) {
  check_quant_mode<AP_RND>(&QuantRow::rnd);
}
TEST(ApFixed, QuantizeRndZero) {
  check_quant_mode<AP_RND_ZERO>(&QuantRow::rnd_zero);
}
TEST(ApFixed, QuantizeRndMinInf) {
  check_quant_mode<AP_RND_MIN_INF>(&QuantRow::rnd_min_inf);
}
TEST(ApFixed, QuantizeRndInf) {
  check_quant_mode<AP_RND_INF>(&QuantRow::rnd_inf);
}
TEST(ApFixed, QuantizeRndConv) {
  check_quant_mode<AP_RND_CONV>(&QuantRow::rnd_conv);
}

TEST(ApFixed, DefaultsAreTruncateAndWrap) {
  static_assert(ap_fixed<8, 4>::qmode == AP_TRN, "default quantization");
  static_assert(ap_fixed<8, 4>::omode == AP_WRAP, "default overflow");
  static_assert(std::is_same<ap_fixed<8, 4>, ap_fixed<8, 4, AP_TRN, AP_WRAP, 0>>::value,
                "defaults");
  const ap_fixed<8, 4> x = -0.03125;  // -0.5 LSB truncates to -1 LSB
  EXPECT_EQ(raw(x), 0b1111'1111u);
  const ap_fixed<8, 4> y = 8.0;  // wraps
  EXPECT_EQ(raw(y), 0b1000'0000u);
}

// ------------------------------------------------------------------------------------------------
// ap_fixed: overflow. Signed destination ap_fixed<8, 4> (-8 .. 7.9375), unsigned ap_ufixed<8, 4>
// (0 .. 15.9375).
// ------------------------------------------------------------------------------------------------

struct OverflowRow {
  const char* name;
  double value;
  std::uint64_t wrap, sat, sat_zero, sat_sym;
};

const OverflowRow kSignedOverflowRows[] = {
    //                          WRAP         SAT          SAT_ZERO     SAT_SYM
    {"max", 7.9375, 0b0111'1111, 0b0111'1111, 0b0111'1111, 0b0111'1111},
    {"max + 1 LSB", 8.0, 0b1000'0000, 0b0111'1111, 0b0000'0000, 0b0111'1111},
    {"far above", 100.0, 0b0100'0000, 0b0111'1111, 0b0000'0000, 0b0111'1111},
    {"min", -8.0, 0b1000'0000, 0b1000'0000, 0b1000'0000, 0b1000'0001},  // SAT_SYM: symmetric min
    {"min - 1 LSB", -8.0625, 0b0111'1111, 0b1000'0000, 0b0000'0000, 0b1000'0001},
    {"far below", -100.0, 0b1100'0000, 0b1000'0000, 0b0000'0000, 0b1000'0001},
    {"-1 LSB", -0.0625, 0b1111'1111, 0b1111'1111, 0b1111'1111, 0b1111'1111},
    {"min + 1 LSB", -7.9375, 0b1000'0001, 0b1000'0001, 0b1000'0001, 0b1000'0001},
};

const OverflowRow kUnsignedOverflowRows[] = {
    //                          WRAP         SAT          SAT_ZERO     SAT_SYM
    {"max", 15.9375, 0b1111'1111, 0b1111'1111, 0b1111'1111, 0b1111'1111},
    {"max + 1 LSB", 16.0, 0b0000'0000, 0b1111'1111, 0b0000'0000, 0b1111'1111},
    {"-1 LSB", -0.0625, 0b1111'1111, 0b0000'0000, 0b0000'0000, 0b0000'0000},
    {"far below", -20.0, 0b1100'0000, 0b0000'0000, 0b0000'0000, 0b0000'0000},
    {"min", 0.0, 0, 0, 0, 0},
};

template <bool kSigned, ap_o_mode O>
void check_overflow_mode(std::uint64_t OverflowRow::*expected) {
  using Dst = typename std::conditional<kSigned, ap_fixed<8, 4, AP_TRN, O>,
                                        ap_ufixed<8, 4, AP_TRN, O>>::type;
  const OverflowRow* rows = kSigned ? kSignedOverflowRows : kUnsignedOverflowRows;
  const std::size_t n = kSigned ? sizeof(kSignedOverflowRows) / sizeof(OverflowRow)
                                : sizeof(kUnsignedOverflowRows) / sizeof(OverflowRow);
  for (std::size_t i = 0; i < n; ++i) {
    const OverflowRow& row = rows[i];
    const Dst from_double = row.value;
    EXPECT_EQ(raw(from_double), row.*expected) << row.name << " from double";
    const ap_fixed<16, 10> src = row.value;  // exact
    const Dst from_fixed = src;
    EXPECT_EQ(raw(from_fixed), row.*expected) << row.name << " from ap_fixed<16,10>";
  }
}

template <bool kSigned>
void check_overflow_all() {
  check_overflow_mode<kSigned, AP_WRAP>(&OverflowRow::wrap);
  check_overflow_mode<kSigned, AP_SAT>(&OverflowRow::sat);
  check_overflow_mode<kSigned, AP_SAT_ZERO>(&OverflowRow::sat_zero);
  check_overflow_mode<kSigned, AP_SAT_SYM>(&OverflowRow::sat_sym);
}

TEST(ApFixed, OverflowSigned) {
  check_overflow_all<true>();
}
TEST(ApFixed, OverflowUnsigned) {
  check_overflow_all<false>();
}

TEST(ApFixed, QuantizationHappensBeforeOverflow) {
  // max + 0.5 LSB rounds up to max + 1 LSB, which then overflows.
  const ap_fixed<8, 4, AP_RND, AP_SAT> sat = 7.96875;
  EXPECT_EQ(raw(sat), 0b0111'1111u);
  const ap_fixed<8, 4, AP_RND, AP_WRAP> wrap = 7.96875;
  EXPECT_EQ(raw(wrap), 0b1000'0000u);
  const ap_fixed<8, 4, AP_TRN, AP_SAT> trn = 7.96875;
  EXPECT_EQ(raw(trn), 0b0111'1111u);
  // min - 0.5 LSB: AP_RND rounds up into range, AP_TRN floors out of range.
  const ap_fixed<8, 4, AP_RND, AP_SAT_ZERO> rnd_in = -8.03125;
  EXPECT_EQ(raw(rnd_in), 0b1000'0000u);
  const ap_fixed<8, 4, AP_TRN, AP_SAT_ZERO> trn_out = -8.03125;
  EXPECT_EQ(raw(trn_out), 0b0000'0000u);
  // Unsigned: -0.5 LSB rounds to zero under AP_RND (no underflow), underflows under AP_TRN.
  const ap_ufixed<8, 4, AP_RND, AP_WRAP> u_rnd = -0.03125;
  EXPECT_EQ(raw(u_rnd), 0b0000'0000u);
  const ap_ufixed<8, 4, AP_TRN, AP_WRAP> u_trn = -0.03125;
  EXPECT_EQ(raw(u_trn), 0b1111'1111u);
}

TEST(ApFixed, ConversionFromIntegers) {
  EXPECT_EQ(raw(ap_fixed<8, 4>(ap_int<8>(5))), 0b0101'0000u);
  EXPECT_EQ(raw(ap_fixed<8, 4>(-3)), 0b1101'0000u);
  EXPECT_EQ(raw(ap_fixed<8, 4>(ap_int<8>(9))), 0b1001'0000u);  // wraps to -7
  EXPECT_EQ(raw(ap_fixed<8, 4, AP_TRN, AP_SAT>(ap_int<8>(9))), 0b0111'1111u);
  EXPECT_EQ(raw(ap_fixed<8, 4, AP_TRN, AP_SAT>(ap_uint<8>(200))), 0b0111'1111u);
  EXPECT_EQ(raw(ap_ufixed<8, 4, AP_TRN, AP_SAT>(-1)), 0b0000'0000u);
  EXPECT_EQ(raw(ap_ufixed<8, 8>(ap_uint<8>(0xA5))), 0b1010'0101u);
  // Integer part: truncation towards zero, like a C cast (Vitis to_int).
  const ap_fixed<8, 4> neg = -2.5;
  EXPECT_EQ(neg.to_int(), -2);
  EXPECT_EQ(ap_int<8>(neg).to_int(), -2);
  const ap_fixed<8, 4> pos = 2.75;
  EXPECT_EQ(pos.to_int(), 2);
  EXPECT_EQ(ap_uint<8>(pos).to_uint(), 2u);
  EXPECT_EQ((ap_fixed<8, 4>(-8.0).to_int64()), -8);
  EXPECT_EQ((ap_fixed<8, 4>(-0.0625).to_int()), 0);
  EXPECT_EQ((ap_ufixed<8, 4>(15.9375).to_uint()), 15u);
}

TEST(ApFixed, ToDouble) {
  EXPECT_EQ((from_raw<ap_fixed<8, 4>>(0b1000'0000).to_double()), -8.0);
  EXPECT_EQ((from_raw<ap_fixed<8, 4>>(0b0111'1111).to_double()), 7.9375);
  EXPECT_EQ((from_raw<ap_ufixed<8, 4>>(0b1111'1111).to_double()), 15.9375);
  EXPECT_EQ((from_raw<ap_fixed<16, 1>>(0b0000'0000'0000'0001).to_double()), 1.0 / 32768.0);
  EXPECT_EQ((from_raw<ap_fixed<64, 1>>(0x8000'0000'0000'0000ull).to_double()), -1.0);
  EXPECT_EQ((ap_fixed<8, 4>(-1.25).to_float()), -1.25f);
}

TEST(ApFixed, IntegerBitsOutsideTheWord) {
  // I > W: ap_fixed<4, 6> has LSB 4 (raw -8 .. 7 = -32 .. 28).
  EXPECT_EQ(raw(ap_fixed<4, 6>(13.0)), 0b0011u);
  EXPECT_EQ(raw(ap_fixed<4, 6, AP_RND>(14.0)), 0b0100u);  // 3.5 LSB rounds up
  EXPECT_EQ(raw(ap_fixed<4, 6, AP_TRN, AP_SAT>(100.0)), 0b0111u);
  EXPECT_EQ((ap_fixed<4, 6>(-32.0).to_int()), -32);
  // I < 0: ap_ufixed<4, -2> has LSB 2^-6 (0 .. 15/64).
  EXPECT_EQ(raw(ap_ufixed<4, -2>(0.1)), 0b0110u);
  EXPECT_EQ(raw(ap_ufixed<4, -2, AP_RND_CONV>(0.1)), 0b0110u);
  EXPECT_EQ(raw(ap_ufixed<4, -2, AP_TRN, AP_SAT>(0.5)), 0b1111u);
  // I = 0: ap_fixed<8, 0> is -0.5 .. 0.49609375.
  EXPECT_EQ(raw(ap_fixed<8, 0>(-0.5)), 0b1000'0000u);
  EXPECT_EQ(raw(ap_fixed<8, 0, AP_RND, AP_SAT>(0.5)), 0b0111'1111u);
}

TEST(ApFixed, ResultWidthsFollowVitis) {
  const ap_fixed<8, 4> a = 1.5;
  const ap_fixed<8, 4> b = -2.25;
  const ap_ufixed<6, 2> u = 0.75;
  static_assert(std::is_same<decltype(a * b), ap_fixed<16, 8>>::value, "a * b");
  static_assert(std::is_same<decltype(a + b), ap_fixed<9, 5>>::value, "a + b");
  static_assert(std::is_same<decltype(a - b), ap_fixed<9, 5>>::value, "a - b");
  static_assert(std::is_same<decltype(a * u), ap_fixed<14, 6>>::value, "a * u");
  static_assert(std::is_same<decltype(u + a), ap_fixed<9, 5>>::value, "u + a");
  static_assert(std::is_same<decltype(u + u), ap_ufixed<7, 3>>::value, "u + u");
  static_assert(std::is_same<decltype(u - u), ap_fixed<7, 3>>::value, "u - u is signed");
  static_assert(std::is_same<decltype(a + 1), ap_fixed<37, 33>>::value, "int is ap_fixed<32,32>");
  static_assert(std::is_same<decltype(a * ap_uint<4>(3)), ap_fixed<12, 8>>::value, "a * u4");
  static_assert(std::is_same<decltype(a / b), ap_fixed<13, 9>>::value, "a / b");
  // Unary minus and shifts: Xilinx's header returns an ap_fixed_base of this format rather than
  // the ap_fixed itself, so compare the format, not the type name.
  static_assert(decltype(-a)::width == 9 && decltype(-a)::iwidth == 5, "-a");
  static_assert(decltype(a << 1)::width == 8 && decltype(a << 1)::iwidth == 4, "shift keeps it");
  EXPECT_EQ((a * b).length(), 16);
  EXPECT_EQ((a + b).length(), 9);
}

TEST(ApFixed, FullPrecisionArithmetic) {
  const ap_fixed<8, 4> a = 1.5;    // 0b0001'1000
  const ap_fixed<8, 4> b = -2.25;  // 0b1101'1100
  EXPECT_EQ(raw(a), 0b0001'1000u);
  EXPECT_EQ(raw(b), 0b1101'1100u);
  EXPECT_EQ(raw(a * b), 0b1111'1100'1010'0000u);                           // -3.375 in Q8.8
  EXPECT_EQ(raw(a + b), 0b1'1111'0100u);                                   // -0.75 in Q5.4
  EXPECT_EQ(raw(a - b), 0b0'0011'1100u);                                   // 3.75
  EXPECT_EQ(raw(-b), 0b0'0010'0100u);                                      // 2.25 in Q5.4
  EXPECT_EQ(raw(-from_raw<ap_fixed<8, 4>>(0b1000'0000)), 0b0'1000'0000u);  // -min is exact
  // Mixed signedness and formats: 0.75 (UQ2.4) * 1.5 = 1.125.
  const ap_ufixed<6, 2> u = 0.75;
  EXPECT_EQ(raw(a * u), 0b00'0001'0010'0000u);
  EXPECT_EQ((a * u).to_double(), 1.125);
  EXPECT_EQ((a + 1).to_double(), 2.5);
  EXPECT_EQ((a * ap_int<4>(-2)).to_double(), -3.0);
  // Division: Vitis (a.raw << F2) / b.raw, truncated towards zero.
  EXPECT_EQ((a / b).to_double(), -0.625);  // -0.6666 truncated to the Q9.4 grid
}

TEST(ApFixed, AssignmentIntoNarrowerFormatQuantizes) {
  const ap_fixed<8, 4> a = 1.25;
  const ap_fixed<8, 4> b = 0.75;
  // a * b = 0.9375 = 7.5 LSB of Q3.3: a tie.
  const ap_fixed<6, 3, AP_TRN> trn = a * b;
  const ap_fixed<6, 3, AP_RND> rnd = a * b;
  const ap_fixed<6, 3, AP_RND_CONV> conv = a * b;
  const ap_fixed<6, 3, AP_RND_ZERO> rnd_zero = a * b;
  EXPECT_EQ(raw(trn), 0b00'0111u);
  EXPECT_EQ(raw(rnd), 0b00'1000u);
  EXPECT_EQ(raw(conv), 0b00'1000u);
  EXPECT_EQ(raw(rnd_zero), 0b00'0111u);
  // a + b = 2.0, saturating into Q1.5 (max 0.96875).
  const ap_fixed<6, 1, AP_TRN, AP_SAT> sat = a + b;
  EXPECT_EQ(raw(sat), 0b01'1111u);
  // Compound assignment quantizes into the left operand's format.
  ap_fixed<8, 4, AP_RND, AP_SAT> acc = 7.0;
  acc += b;  // 7.75
  EXPECT_EQ(raw(acc), 0b0111'1100u);
  acc += b;  // 8.5 saturates
  EXPECT_EQ(raw(acc), 0b0111'1111u);
  acc *= ap_fixed<8, 4>(-0.0625);  // -0.49609375 = -7.9375 LSB: rounds to -8 LSB
  EXPECT_EQ(raw(acc), 0b1111'1000u);
  ap_fixed<8, 4> inc = 7.5;
  ++inc;  // wraps
  EXPECT_EQ(raw(inc), 0b1000'1000u);
}

TEST(ApFixed, ShiftsMoveRawBitsWithoutSaturation) {
  const ap_fixed<8, 4, AP_TRN, AP_SAT> s = 1.5;  // 0b0001'1000
  EXPECT_EQ(raw(s << 2), 0b0110'0000u);
  EXPECT_EQ(raw(s << 3), 0b1100'0000u);   // no saturation on shifts (Vitis)
  const ap_fixed<8, 4, AP_RND> n = -1.5;  // 0b1110'1000
  EXPECT_EQ(raw(n >> 2), 0b1111'1010u);
  EXPECT_EQ(raw(n >> 4), 0b1111'1110u);  // arithmetic, and no rounding on shifts
  EXPECT_EQ(raw(n << -1), 0b1111'0100u);
  EXPECT_EQ(raw(n >> ap_uint<2>(1)), 0b1111'0100u);
  ap_fixed<8, 4> m = -1.5;
  m >>= 1;
  EXPECT_EQ(raw(m), 0b1111'0100u);
  m <<= 2;
  EXPECT_EQ(raw(m), 0b1101'0000u);
  EXPECT_EQ(raw(s.lshift<2>()), 0b0001'1000u);
  EXPECT_EQ(s.lshift<2>().to_double(), 6.0);
  EXPECT_EQ(s.rshift<1>().to_double(), 0.75);
}

TEST(ApFixed, Comparisons) {
  const ap_fixed<8, 4> a = 1.5;
  EXPECT_TRUE((a > ap_fixed<16, 8>(1.4375)));
  EXPECT_TRUE((a == ap_ufixed<4, 2>(1.5)));
  EXPECT_TRUE((a != ap_ufixed<4, 2>(1.25)));
  EXPECT_TRUE(a < 2);
  EXPECT_TRUE(a >= 1);
  EXPECT_TRUE(a <= ap_int<4>(1) + 1);
  EXPECT_TRUE(a == 1.5);
  EXPECT_TRUE(1.0 < a);
  EXPECT_TRUE((ap_fixed<8, 4>(-0.0625) < ap_fixed<4, 4>(0)));
  EXPECT_TRUE((ap_fixed<8, 4>(-8.0) < ap_ufixed<8, 4>(0.0625)));
  EXPECT_FALSE((ap_fixed<8, 4>(-1.0) == ap_ufixed<8, 4>(15.0)));
  EXPECT_TRUE((!ap_fixed<8, 4>(0.0)));
  EXPECT_TRUE(static_cast<bool>(a));
}

TEST(ApFixed, RawBitsRangeAndBitAccess) {
  ap_fixed<8, 4> a = 1.5;
  EXPECT_EQ(a.range().to_uint(), 0b0001'1000u);
  EXPECT_EQ(a.range(4, 3).to_uint(), 0b11u);
  a.range(7, 4) = 0b1111;
  EXPECT_EQ(raw(a), 0b1111'1000u);
  EXPECT_EQ(a.to_double(), -0.5);
  a[0] = 1;
  EXPECT_EQ(raw(a), 0b1111'1001u);
  EXPECT_TRUE(a[7]);
  a.range() = ap_uint<8>(0b0010'0000);
  EXPECT_EQ(a.to_double(), 2.0);
  const ap_uint<8> bits = a.range();
  EXPECT_EQ(bits.to_uint(), 0b0010'0000u);
#ifndef LDC_VENDOR_HLS
  // Emulation only: Xilinx's open-source header (2019) does not compile bitsToFixed for W <= 64
  // (it calls ap_private::set_bits, which does not exist); the core does not use it.
  EXPECT_EQ((ap_fixed<8, 4>::bitsToFixed(0b1111'1111).to_double()), -0.0625);
#endif
  a.setBits(0b0000'0001);
  EXPECT_EQ(a.to_double(), 0.0625);
  EXPECT_EQ(a.length(), 8);
  EXPECT_EQ(a.wl(), 8);
  EXPECT_EQ(a.iwl(), 4);
}

// ------------------------------------------------------------------------------------------------
// hls::stream
// ------------------------------------------------------------------------------------------------

TEST(HlsStream, FifoOrder) {
  hls::stream<ap_uint<12>> s("fifo");
  EXPECT_TRUE(s.empty());
  EXPECT_FALSE(s.full());
  for (unsigned i = 0; i < 5; ++i) s.write(ap_uint<12>(i * 100));
  EXPECT_EQ(s.size(), 5u);
  EXPECT_EQ(s.read().to_uint(), 0u);
  ap_uint<12> v;
  s.read(v);
  EXPECT_EQ(v.to_uint(), 100u);
  s >> v;
  EXPECT_EQ(v.to_uint(), 200u);
  s << ap_uint<12>(999);
  EXPECT_EQ(s.read().to_uint(), 300u);
  EXPECT_TRUE(s.read_nb(v));
  EXPECT_EQ(v.to_uint(), 400u);
  EXPECT_EQ(s.read().to_uint(), 999u);
  EXPECT_TRUE(s.empty());
  EXPECT_FALSE(s.read_nb(v));
  EXPECT_EQ(v.to_uint(), 400u);  // left alone, as in Vitis C simulation
}

TEST(HlsStream, LongInterleavedTrafficKeepsOrder) {
  hls::stream<int, 16> s;  // DEPTH is accepted; the emulated FIFO is unbounded
  int next_write = 0;
  int next_read = 0;
  for (int round = 0; round < 200; ++round) {
    for (int k = 0; k < 700; ++k) EXPECT_TRUE(s.write_nb(next_write++));
    for (int k = 0; k < 600; ++k) ASSERT_EQ(s.read(), next_read++);
  }
  while (!s.empty()) ASSERT_EQ(s.read(), next_read++);
  EXPECT_EQ(next_read, next_write);
  EXPECT_FALSE(s.full());
}

// hls_stream.h is the project's own in both builds (the vendor folder has none), so these run
// against the vendor ap types too.
TEST(HlsStream, PeakOccupancyAndName) {
  hls::stream<int> s("peak");
  EXPECT_EQ(s.emu_name(), "peak");
  for (int k = 0; k < 5; ++k) s.write(k);
  s.read();
  s.read();
  for (int k = 0; k < 3; ++k) s.write(k);
  EXPECT_EQ(s.size(), 6u);
  EXPECT_EQ(s.emu_max_size(), 6u);
  while (!s.empty()) s.read();
  EXPECT_EQ(s.emu_max_size(), 6u);
}

TEST(HlsStream, ReadNbOfEmptyStreamLeavesArgumentAlone) {
  hls::stream<ap_uint<8>> s("idle");
  ap_uint<8> v = 0b1010'0101;
  EXPECT_FALSE(s.read_nb(v));
  EXPECT_EQ(v.to_uint(), 0b1010'0101u);
  s.write(3);
  EXPECT_TRUE(s.read_nb(v));
  EXPECT_EQ(v.to_uint(), 3u);
  EXPECT_FALSE(s.read_nb(v));  // not a deadlock: the run goes on
  EXPECT_EQ(v.to_uint(), 3u);
}

// A blocking read of an empty stream would wait forever in hardware; like Vitis C simulation the
// model stops the run, naming the stream. Every blocking form: read(), read(T&), operator>>.
TEST(HlsStreamDeathTest, BlockingReadOfEmptyStreamStopsTheRun) {
  EXPECT_DEATH(
      {
        hls::stream<ap_uint<8>> s("starved");
        s.read();
      },
      "'starved' is read while empty");
  EXPECT_DEATH(
      {
        hls::stream<ap_uint<8>> s("starved_ref");
        ap_uint<8> v;
        s.read(v);
      },
      "'starved_ref' is read while empty");
  EXPECT_DEATH(
      {
        hls::stream<int> s("starved_op");
        s.write(1);
        int v = 0;
        s >> v;
        s >> v;
      },
      "'starved_op' is read while empty");
}

// ------------------------------------------------------------------------------------------------
// ap_axiu / ap_axis / hls::axis
// ------------------------------------------------------------------------------------------------

TEST(ApAxi, SideChannelWidths) {
  using Beat = ap_axiu<24, 1, 1, 1>;
  static_assert(std::is_same<decltype(Beat::data), ap_uint<24>>::value, "data");
  static_assert(std::is_same<decltype(Beat::keep), ap_uint<3>>::value, "keep");
  static_assert(std::is_same<decltype(Beat::strb), ap_uint<3>>::value, "strb");
  static_assert(std::is_same<decltype(Beat::user), ap_uint<1>>::value, "user");
  static_assert(std::is_same<decltype(Beat::last), ap_uint<1>>::value, "last");
  static_assert(std::is_same<decltype(Beat::id), ap_uint<1>>::value, "id");
  static_assert(std::is_same<decltype(Beat::dest), ap_uint<1>>::value, "dest");
  static_assert(std::is_same<decltype(ap_axis<10, 2, 3, 4>::data), ap_int<10>>::value, "signed");
  static_assert(std::is_same<decltype(ap_axis<10, 2, 3, 4>::keep), ap_uint<2>>::value, "keep");
  static_assert(std::is_same<decltype(ap_axis<10, 2, 3, 4>::dest), ap_uint<4>>::value, "dest");
  static_assert(std::is_same<decltype(hls::axis<ap_uint<32>, 1, 1, 1>::keep), ap_uint<4>>::value,
                "hls::axis keep");
#ifndef LDC_VENDOR_HLS
  // Emulation only: value-initialized fields are 0 here, undefined with Xilinx's ap_int.h.
  const Beat zero{};
  EXPECT_EQ(zero.data.to_uint(), 0u);
  EXPECT_EQ(zero.last.to_uint(), 0u);
#endif
}

TEST(ApAxi, BeatsThroughAStream) {
  using Beat = ap_axiu<24, 1, 1, 1>;
  hls::stream<Beat> s("video");
  for (unsigned i = 0; i < 4; ++i) {
    Beat b;
    b.data = 0xABCDEF + i;
    b.keep = -1;
    b.strb = -1;
    b.user = (i == 0);
    b.last = (i == 3);
    s.write(b);
  }
  const Beat first = s.read();
  EXPECT_EQ(first.data.to_uint(), 0xAB'CDEFu);
  EXPECT_EQ(first.keep.to_uint(), 0b111u);
  EXPECT_EQ(first.user.to_uint(), 1u);
  EXPECT_EQ(first.last.to_uint(), 0u);
  s.read();
  s.read();
  const Beat last = s.read();
  EXPECT_EQ(last.data.to_uint(), 0xAB'CDF2u);
  EXPECT_EQ(last.user.to_uint(), 0u);
  EXPECT_EQ(last.last.to_uint(), 1u);
  EXPECT_EQ(last.data.range(23, 16).to_uint(), 0xABu);
}

}  // namespace

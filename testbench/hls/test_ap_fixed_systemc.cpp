// SPDX-License-Identifier: Apache-2.0
// Randomized bit-exact comparison of the ap_fixed stand-in against SystemC sc_fixed/sc_ufixed.
//
// For every quantization mode x overflow mode and a set of (W, I) formats (including I > W and
// I <= 0), random values are converted from doubles, from wider and coarser fixed-point formats
// (which produce exact ties) and from full-precision a * b and a + b, and the raw bits compared.
// Seed: std::mt19937_64 with a fixed default, overridable with the environment variable
// LDC_TEST_SEED; it is printed at start.
#define SC_INCLUDE_FX
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <systemc>
#include <type_traits>
#include <vector>

#include "ap_fixed.h"

// libsystemc references sc_main; GoogleTest's main runs the tests, so this is never called.
int sc_main(int /*argc*/, char* /*argv*/[]) {
  return 0;
}

namespace {

constexpr std::uint64_t kDefaultSeed = 0x1DC0'5EED'2024'0001ull;
constexpr int kDoubleSamples = 160;
constexpr int kSourceSamples = 100;
constexpr int kArithSamples = 50;
constexpr int kMaxReported = 8;

std::uint64_t test_seed() {
  static const std::uint64_t seed = [] {
    const char* env = std::getenv("LDC_TEST_SEED");
    const std::uint64_t s = env != nullptr ? std::strtoull(env, nullptr, 0) : kDefaultSeed;
    std::cout << "[   SEED   ] LDC_TEST_SEED=0x" << std::hex << s << std::dec
              << (env != nullptr ? " (from environment)" : " (default)") << "\n";
    return s;
  }();
  return seed;
}

constexpr sc_dt::sc_q_mode to_sc(ap_q_mode q) {
  return q == AP_RND           ? sc_dt::SC_RND
         : q == AP_RND_ZERO    ? sc_dt::SC_RND_ZERO
         : q == AP_RND_MIN_INF ? sc_dt::SC_RND_MIN_INF
         : q == AP_RND_INF     ? sc_dt::SC_RND_INF
         : q == AP_RND_CONV    ? sc_dt::SC_RND_CONV
         : q == AP_TRN_ZERO    ? sc_dt::SC_TRN_ZERO
                               : sc_dt::SC_TRN;
}

constexpr sc_dt::sc_o_mode to_sc(ap_o_mode o) {
  return o == AP_SAT        ? sc_dt::SC_SAT
         : o == AP_SAT_ZERO ? sc_dt::SC_SAT_ZERO
         : o == AP_SAT_SYM  ? sc_dt::SC_SAT_SYM
                            : sc_dt::SC_WRAP;
}

const char* name(ap_q_mode q) {
  static const char* const kNames[] = {"AP_RND",      "AP_RND_ZERO", "AP_RND_MIN_INF", "AP_RND_INF",
                                       "AP_RND_CONV", "AP_TRN",      "AP_TRN_ZERO"};
  return kNames[q];
}

const char* name(ap_o_mode o) {
  static const char* const kNames[] = {"AP_SAT", "AP_SAT_ZERO", "AP_SAT_SYM", "AP_WRAP",
                                       "AP_WRAP_SM"};
  return kNames[o];
}

/// A fixed-point format known at run time (SystemC side: sc_fix / sc_ufix).
struct Fmt {
  int w;
  int i;
  bool s;
  ap_q_mode q;
  ap_o_mode o;
  std::string str() const {
    std::ostringstream os;
    os << (s ? "ap_fixed<" : "ap_ufixed<") << w << "," << i << "," << name(q) << "," << name(o)
       << ">";
    return os.str();
  }
};

/// The low w bits set (w in 0..64).
std::uint64_t low_mask(int w) {
  return w >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << static_cast<unsigned>(w)) - 1u;
}

std::string hex(std::uint64_t v) {
  std::ostringstream os;
  os << "0x" << std::hex << v;
  return os.str();
}

/// Raw bits of `value` converted into `dst` by SystemC (assignment keeps dst's format).
template <typename Value>
std::uint64_t sc_convert(const Fmt& dst, const Value& value) {
  if (dst.s) {
    sc_dt::sc_fix x(dst.w, dst.i, to_sc(dst.q), to_sc(dst.o));
    x = value;
    return x.range(dst.w - 1, 0).to_uint64();
  }
  sc_dt::sc_ufix x(dst.w, dst.i, to_sc(dst.q), to_sc(dst.o));
  x = value;
  return x.range(dst.w - 1, 0).to_uint64();
}

/// A SystemC value of format `f` (default modes) holding the raw bits.
sc_dt::sc_fxval sc_from_raw(const Fmt& f, std::uint64_t bits) {
  if (f.s) {
    sc_dt::sc_fix x(f.w, f.i, sc_dt::SC_TRN, sc_dt::SC_WRAP);
    x.range(f.w - 1, 0) = static_cast<sc_dt::uint64>(bits);
    return sc_dt::sc_fxval(x);
  }
  sc_dt::sc_ufix x(f.w, f.i, sc_dt::SC_TRN, sc_dt::SC_WRAP);
  x.range(f.w - 1, 0) = static_cast<sc_dt::uint64>(bits);
  return sc_dt::sc_fxval(x);
}

/// The emulation side of one destination format: conversions compiled for that format.
struct ApOps {
  Fmt dst;
  Fmt wide_signed;    // more fraction bits (ties) and more integer bits (overflow)
  Fmt wide_unsigned;  // same, unsigned
  Fmt coarse;         // fewer fraction bits, more integer bits (appends zeros, overflows)
  Fmt arith_a;        // operands of a * b, a + b, b - a
  Fmt arith_b;
  std::uint64_t (*from_double)(double);
  std::uint64_t (*from_wide_signed)(std::uint64_t);
  std::uint64_t (*from_wide_unsigned)(std::uint64_t);
  std::uint64_t (*from_coarse)(std::uint64_t);
  std::uint64_t (*product)(std::uint64_t, std::uint64_t);
  std::uint64_t (*sum)(std::uint64_t, std::uint64_t);
  std::uint64_t (*difference)(std::uint64_t, std::uint64_t);
};

template <int W, int I, bool S, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP>
using ApType = typename std::conditional<S, ap_fixed<W, I, Q, O>, ap_ufixed<W, I, Q, O>>::type;

template <typename T>
T ap_from_raw(std::uint64_t bits) {
  T x;
  x.range() = bits;
  return x;
}

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O>
struct ApDst {
  using Ap = ApType<W, I, S, Q, O>;
  static constexpr int kWS = W + 6 > 64 ? 64 : W + 6;
  static constexpr int kIS = I + (kWS - W) / 3;
  static constexpr int kWA = W / 2 + 2 > 32 ? 32 : W / 2 + 2;
  static constexpr int kIA = I / 2 + 1;
  using WideS = ApType<kWS, kIS, true>;
  using WideU = ApType<kWS, kIS, false>;
  using Coarse = ApType<W, I + 3, true>;
  using A = ApType<kWA, kIA, true>;
  using B = ApType<kWA - 1, kIA - 1, false>;

  static std::uint64_t bits(const Ap& x) { return x.range().to_uint64(); }
  static std::uint64_t from_double(double d) { return bits(Ap(d)); }
  template <typename Src>
  static std::uint64_t from_src(std::uint64_t raw) {
    return bits(Ap(ap_from_raw<Src>(raw)));
  }
  static std::uint64_t product(std::uint64_t a, std::uint64_t b) {
    return bits(Ap(ap_from_raw<A>(a) * ap_from_raw<B>(b)));
  }
  static std::uint64_t sum(std::uint64_t a, std::uint64_t b) {
    return bits(Ap(ap_from_raw<A>(a) + ap_from_raw<B>(b)));
  }
  static std::uint64_t difference(std::uint64_t a, std::uint64_t b) {
    return bits(Ap(ap_from_raw<B>(b) - ap_from_raw<A>(a)));
  }
  static ApOps ops() {
    return ApOps{{W, I, S, Q, O},
                 {kWS, kIS, true, AP_TRN, AP_WRAP},
                 {kWS, kIS, false, AP_TRN, AP_WRAP},
                 {W, I + 3, true, AP_TRN, AP_WRAP},
                 {kWA, kIA, true, AP_TRN, AP_WRAP},
                 {kWA - 1, kIA - 1, false, AP_TRN, AP_WRAP},
                 &from_double,
                 &from_src<WideS>,
                 &from_src<WideU>,
                 &from_src<Coarse>,
                 &product,
                 &sum,
                 &difference};
  }
};

/// Collects mismatches of one test and reports the first few with their inputs.
class Mismatches {
 public:
  void check(const Fmt& dst, const std::string& input, std::uint64_t emu, std::uint64_t sc) {
    ++checked_;
    if (emu == sc) return;
    if (count_ < kMaxReported) {
      ADD_FAILURE() << dst.str() << " from " << input << ": emu raw " << hex(emu)
                    << ", SystemC raw " << hex(sc);
    }
    ++count_;
  }
  int count() const { return count_; }
  long checked_count() const { return checked_; }

 private:
  int count_ = 0;
  long checked_ = 0;
};

/// Random doubles around the format's range: LSB grid points, exact half-LSB ties, values beyond
/// the range on both sides, arbitrary mantissas over a wide exponent span, and fixed corners.
double random_double(const Fmt& f, std::mt19937_64& rng) {
  const int frac = f.w - f.i;
  const double lsb = std::ldexp(1.0, -frac);
  const double max = f.s ? std::ldexp(1.0, f.i - 1) - lsb : std::ldexp(1.0, f.i) - lsb;
  const double min = f.s ? -std::ldexp(1.0, f.i - 1) : 0.0;
  const std::uint64_t pick = rng() % 16;
  if (pick < 8) {
    // (r + k / 256) LSB with r spanning the range plus two bits; k = 128 is an exact tie.
    const int span = std::min(f.w + 2, 60);
    const auto r =
        static_cast<std::int64_t>(rng() >> (64 - span)) - (std::int64_t{1} << (span - 1));
    const std::uint64_t ksel = rng() % 4;
    const double k = ksel == 0 ? 128.0 : ksel == 1 ? 0.0 : static_cast<double>(rng() % 256);
    return std::ldexp(static_cast<double>(r) * 256.0 + k, -frac - 8);
  }
  if (pick < 13) {
    const double m = std::ldexp(static_cast<double>(rng() >> 11), -53);
    const int e = static_cast<int>(rng() % static_cast<std::uint64_t>(f.w + 24)) - frac - 12;
    return (rng() & 1) ? std::ldexp(m, e) : -std::ldexp(m, e);
  }
  const double corners[] = {0.0,     -0.0,     max,       min,       max + lsb / 2, min - lsb / 2,
                            lsb / 2, -lsb / 2, max + lsb, min - lsb, 1e300,         -1e300,
                            1e-300,  -1e-300,  lsb,       -lsb};
  return corners[rng() % (sizeof(corners) / sizeof(corners[0]))];
}

/// Random raw bits of format f: full width, or narrowed (near the destination range),
/// sign- or zero-extended to the width.
std::uint64_t random_raw(const Fmt& f, int narrow_bits, std::mt19937_64& rng) {
  const int k = (rng() & 1) ? f.w : std::max(1, std::min(f.w, narrow_bits));
  std::uint64_t bits = rng() & low_mask(k);
  if (f.s && k < 64 && ((bits >> (k - 1)) & 1u)) bits |= ~low_mask(k);
  return bits & low_mask(f.w);
}

/// One destination format and mode pair: doubles, three fixed-point sources, arithmetic.
void check_format(const ApOps& ops, std::mt19937_64& rng, Mismatches& mm) {
  const Fmt& dst = ops.dst;
  for (int n = 0; n < kDoubleSamples; ++n) {
    const double d = random_double(dst, rng);
    std::ostringstream in;
    in << "double " << std::setprecision(17) << d;
    mm.check(dst, in.str(), ops.from_double(d), sc_convert(dst, d));
  }
  struct Source {
    const Fmt& fmt;
    std::uint64_t (*convert)(std::uint64_t);
    int narrow_bits;
  };
  const Source sources[] = {{ops.wide_signed, ops.from_wide_signed, dst.w + 1},
                            {ops.wide_unsigned, ops.from_wide_unsigned, dst.w + 1},
                            {ops.coarse, ops.from_coarse, dst.w - 2}};
  for (const Source& src : sources) {
    for (int n = 0; n < kSourceSamples; ++n) {
      const std::uint64_t raw = random_raw(src.fmt, src.narrow_bits, rng);
      mm.check(dst, src.fmt.str() + " raw " + hex(raw), src.convert(raw),
               sc_convert(dst, sc_from_raw(src.fmt, raw)));
    }
  }
  for (int n = 0; n < kArithSamples; ++n) {
    const std::uint64_t a = random_raw(ops.arith_a, ops.arith_a.w, rng);
    const std::uint64_t b = random_raw(ops.arith_b, ops.arith_b.w, rng);
    const sc_dt::sc_fxval sa = sc_from_raw(ops.arith_a, a);
    const sc_dt::sc_fxval sb = sc_from_raw(ops.arith_b, b);
    const std::string in =
        ops.arith_a.str() + " " + hex(a) + " and " + ops.arith_b.str() + " " + hex(b);
    mm.check(dst, "a * b, " + in, ops.product(a, b), sc_convert(dst, sa * sb));
    mm.check(dst, "a + b, " + in, ops.sum(a, b), sc_convert(dst, sa + sb));
    mm.check(dst, "b - a, " + in, ops.difference(a, b), sc_convert(dst, sb - sa));
  }
}

template <int W, int I, bool S, ap_q_mode Q>
void check_all_overflow(std::mt19937_64& rng, Mismatches& mm) {
  check_format(ApDst<W, I, S, Q, AP_WRAP>::ops(), rng, mm);
  check_format(ApDst<W, I, S, Q, AP_SAT>::ops(), rng, mm);
  check_format(ApDst<W, I, S, Q, AP_SAT_ZERO>::ops(), rng, mm);
  check_format(ApDst<W, I, S, Q, AP_SAT_SYM>::ops(), rng, mm);
}

/// Every quantization mode x every overflow mode for format <W, I, S>.
template <int W, int I, bool S>
void check_all_modes(std::mt19937_64& rng, Mismatches& mm) {
  check_all_overflow<W, I, S, AP_TRN>(rng, mm);
  check_all_overflow<W, I, S, AP_TRN_ZERO>(rng, mm);
  check_all_overflow<W, I, S, AP_RND>(rng, mm);
  check_all_overflow<W, I, S, AP_RND_ZERO>(rng, mm);
  check_all_overflow<W, I, S, AP_RND_MIN_INF>(rng, mm);
  check_all_overflow<W, I, S, AP_RND_INF>(rng, mm);
  check_all_overflow<W, I, S, AP_RND_CONV>(rng, mm);
}

class ApFixedSystemC : public testing::Test {
 protected:
  void SetUp() override { rng_.seed(test_seed() ^ std::hash<std::string>()(test_name())); }
  void TearDown() override {
    EXPECT_EQ(mm_.count(), 0) << mm_.count() << " of " << mm_.checked_count()
                              << " conversions differ (seed LDC_TEST_SEED=0x" << std::hex
                              << test_seed() << ")";
    EXPECT_GT(mm_.checked_count(), 0);
  }
  static std::string test_name() {
    return testing::UnitTest::GetInstance()->current_test_info()->name();
  }

  std::mt19937_64 rng_;
  Mismatches mm_;
};

TEST_F(ApFixedSystemC, Q4_4) {
  check_all_modes<8, 4, true>(rng_, mm_);
  check_all_modes<8, 4, false>(rng_, mm_);
}

TEST_F(ApFixedSystemC, IntegerBitsAboveWidth) {
  check_all_modes<6, 9, true>(rng_, mm_);
  check_all_modes<6, 9, false>(rng_, mm_);
}

TEST_F(ApFixedSystemC, NoIntegerBits) {
  check_all_modes<8, 0, true>(rng_, mm_);
  check_all_modes<7, -3, false>(rng_, mm_);
  check_all_modes<10, -2, true>(rng_, mm_);
}

TEST_F(ApFixedSystemC, MidWidths) {
  check_all_modes<16, 3, true>(rng_, mm_);
  check_all_modes<24, 10, false>(rng_, mm_);
  check_all_modes<33, 17, true>(rng_, mm_);
}

TEST_F(ApFixedSystemC, WideWidths) {
  check_all_modes<53, 26, true>(rng_, mm_);
  check_all_modes<64, 32, true>(rng_, mm_);
  check_all_modes<64, 20, false>(rng_, mm_);
}

TEST_F(ApFixedSystemC, TinyWidths) {
  check_all_modes<1, 1, true>(rng_, mm_);
  check_all_modes<2, 1, false>(rng_, mm_);
  check_all_modes<3, 3, true>(rng_, mm_);
}

}  // namespace

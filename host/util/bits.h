// SPDX-License-Identifier: Apache-2.0
// Two's-complement fields of hardware words: the one place the host and the models unpack them.
#pragma once

#include <cstdint>

namespace ldc {

/// The low `width` bits set (width 0..64).
constexpr std::uint64_t low_mask(int width) {
  return width >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << width) - 1;
}

/// Bits [width-1:0] of v read as a two's-complement number (width 1..64); higher bits of v are
/// ignored. XOR-then-subtract the sign bit: no shift of a negative value, no overflow.
constexpr std::int64_t sign_extend(std::uint64_t v, int width) {
  const std::uint64_t sign = std::uint64_t{1} << (width - 1);
  return static_cast<std::int64_t>((v & low_mask(width)) ^ sign) - static_cast<std::int64_t>(sign);
}

/// Bits [width-1:0] of v, as a signed or an unsigned field.
constexpr std::int64_t field_value(std::uint64_t v, int width, bool is_signed) {
  return is_signed ? sign_extend(v, width) : static_cast<std::int64_t>(v & low_mask(width));
}

}  // namespace ldc

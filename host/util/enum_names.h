// SPDX-License-Identifier: Apache-2.0
// Table-driven enum <-> name conversion: one table per enum gives its spelling, its parser (whose
// error lists the allowed names) and the list of names the CLI's validators check against.
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <string>
#include <vector>

#include "host/util/error.h"

namespace ldc {

/// One row of an enum's name table.
template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// An enum's name table: every value once, in the order the names are listed to users.
template <class E, std::size_t N>
using EnumNames = std::array<EnumName<E>, N>;

/// The name of `value` ("unknown" if the table lacks it).
template <class E, std::size_t N>
std::string enum_name(const EnumNames<E, N>& table, E value) {
  for (const auto& row : table) {
    if (row.value == value) return row.name;
  }
  return "unknown";
}

/// All names, in table order (for CLI::IsMember).
template <class E, std::size_t N>
std::vector<std::string> enum_names(const EnumNames<E, N>& table) {
  std::vector<std::string> out;
  for (const auto& row : table) out.emplace_back(row.name);
  return out;
}

/// "a, b or c".
template <class E, std::size_t N>
std::string enum_names_text(const EnumNames<E, N>& table) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) s += i + 1 == N ? " or " : ", ";
    s += table[i].name;
  }
  return s;
}

/// The value named `name` (ASCII case ignored with `ignore_case`); otherwise
/// ldc::Error(kUsage) "unknown <what> '<name>' (expected a, b or c)".
template <class E, std::size_t N>
E enum_from_name(const EnumNames<E, N>& table, const std::string& name, const std::string& what,
                 bool ignore_case = false) {
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string key = ignore_case ? lower(name) : name;
  for (const auto& row : table) {
    if ((ignore_case ? lower(row.name) : std::string(row.name)) == key) return row.value;
  }
  throw Error("unknown " + what + " '" + name + "' (expected " + enum_names_text(table) + ")",
              Error::kUsage);
}

}  // namespace ldc

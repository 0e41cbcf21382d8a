// SPDX-License-Identifier: Apache-2.0
// Robust statistics shared by the calibrators: medians and the MAD-based outlier scale.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ldc {

/// Median by selection; for an even count the upper of the two middle values (what every
/// outlier rule here was tuned with). 0 for an empty set.
inline double upper_median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// Median; for an even count the mean of the two middle values. 0 for an empty set.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// 1.4826: the MAD of a normal distribution times this is its standard deviation.
constexpr double kMadToSigma = 1.4826;

/// Robust standard deviation of residuals that are already centred on zero:
/// kMadToSigma * upper_median(|r|). Pass absolute values.
inline double robust_sigma_of_abs(const std::vector<double>& abs_residuals) {
  return kMadToSigma * upper_median(abs_residuals);
}

}  // namespace ldc

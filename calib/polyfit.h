// SPDX-License-Identifier: Apache-2.0
// Small polynomial helpers of the radial fits: weighted least squares, evaluation, derivative.
#pragma once

#include <vector>

namespace ldc {

/// Weighted least squares y ~ sum_k c_k x^k (degree `deg`; `w` empty = unit weights), x scaled
/// internally for conditioning. Returns c_0..c_deg.
std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& w, int deg);
/// sum_k c_k x^k.
double polyval(const std::vector<double>& c, double x);
/// d/dx sum_k c_k x^k.
double polyder(const std::vector<double>& c, double x);

}  // namespace ldc

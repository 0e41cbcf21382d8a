// SPDX-License-Identifier: Apache-2.0
// Small polynomial helpers of the radial fits: weighted least squares, evaluation, derivative.
#include "calib/polyfit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ldc {

std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& w, int deg) {
  const auto n = static_cast<Eigen::Index>(x.size());
  double scale = 0;
  for (double v : x) scale = std::max(scale, std::abs(v));
  scale = scale > 0 ? scale : 1.0;
  Eigen::MatrixXd a(n, deg + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const double sw = std::sqrt(w.empty() ? 1.0 : w[iu]);
    double p = 1;
    for (int k = 0; k <= deg; ++k) {
      a(i, k) = sw * p;
      p *= x[iu] / scale;
    }
    b(i) = sw * y[iu];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  std::vector<double> out(static_cast<std::size_t>(deg) + 1);
  double s = 1;
  for (int k = 0; k <= deg; ++k) {
    out[static_cast<std::size_t>(k)] = c(k) / s;
    s *= scale;
  }
  return out;
}

double polyval(const std::vector<double>& c, double x) {
  double v = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * x + *it;
  return v;
}

double polyder(const std::vector<double>& c, double x) {
  double v = 0;
  for (std::size_t k = c.size(); k-- > 1;) v = v * x + static_cast<double>(k) * c[k];
  return v;
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Chart drawing shared by the PNG figures: font, text, tick steps and labels, dashed lines.
#include "host/util/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ldc {

void chart_text(cv::Mat& image, const std::string& text, cv::Point origin, double scale,
                const cv::Scalar& colour, int thickness, int line_type) {
  cv::putText(image, text, origin, kChartFont, scale, colour, thickness, line_type);
}

cv::Size chart_text_size(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kChartFont, scale, 1, &baseline);
}

double chart_nice_step(double range, int target) {
  const double raw = range / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

int chart_decimals(double step) {
  return step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
}

std::string chart_number(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  return buf;
}

void chart_dashed_hline(cv::Mat& image, int y, int x0, int x1, const cv::Scalar& colour, int dash,
                        int period) {
  for (int x = x0; x < x1; x += period)
    cv::line(image, {x, y}, {std::min(x + dash, x1), y}, colour, 1);
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Chart drawing shared by the PNG figures (sweep plots, calibration residual plots): the font,
// text, tick steps and their labels, dashed reference lines. OpenCV drawing on a BGR image.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace ldc {

/// The font of every chart.
constexpr int kChartFont = cv::FONT_HERSHEY_SIMPLEX;

/// Draws `text` with its baseline starting at `origin`, in the chart font.
void chart_text(cv::Mat& image, const std::string& text, cv::Point origin, double scale,
                const cv::Scalar& colour, int thickness = 1, int line_type = cv::LINE_8);

/// Size of `text` in the chart font at `scale`, thickness 1 (without the baseline).
cv::Size chart_text_size(const std::string& text, double scale);

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` intervals over
/// `range` (> 0).
double chart_nice_step(double range, int target);

/// Decimals that show every multiple of a tick step: 0 for steps >= 1, else ceil(-log10(step)).
int chart_decimals(double step);

/// `value` printed with `decimals` decimals ("%.*f").
std::string chart_number(double value, int decimals);

/// A horizontal dashed line at `y` from x0 to x1: `dash` px drawn every `period` px.
void chart_dashed_hline(cv::Mat& image, int y, int x0, int x1, const cv::Scalar& colour,
                        int dash = 8, int period = 16);

}  // namespace ldc

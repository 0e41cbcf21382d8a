// SPDX-License-Identifier: Apache-2.0
// Diagnostic overlays: detected points and magnified residual vectors drawn on a view.
#include "calib/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {

double choose_residual_scale(const std::vector<double>& residual_lengths_px,
                             double target_length_px) {
  double longest = 0;
  for (double r : residual_lengths_px)
    if (std::isfinite(r)) longest = std::max(longest, r);
  if (!(longest > 0) || !(target_length_px > 0)) return 1;
  const double ideal = target_length_px / longest;
  if (ideal <= 1) return 1;
  const double decade = std::pow(10.0, std::floor(std::log10(ideal)));
  double best = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade <= ideal * (1 + 1e-12)) best = m * decade;
  return best;
}

cv::Mat draw_residual_overlay(const cv::Mat& image, const OverlayContent& content) {
  cv::Mat out;
  if (image.channels() == 1) {
    cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, out, cv::COLOR_BGRA2BGR);
  } else {
    out = image.clone();
  }
  if (out.depth() != CV_8U) out.convertTo(out, CV_8U);
  const double size = std::max(out.cols, out.rows);
  const int thickness = std::max(1, static_cast<int>(std::lround(size / 800.0)));
  const int radius = std::max(3, static_cast<int>(std::lround(size / 200.0)));
  const cv::Scalar green(0, 200, 0), red(0, 0, 255), yellow(0, 230, 255);
  constexpr int kShift = 4;  // sub-pixel drawing: coordinates in 1/16 px
  auto fixed = [](const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x * (1 << kShift))),
                     static_cast<int>(std::lround(p.y * (1 << kShift))));
  };
  for (std::size_t i = 0; i < content.detected.size(); ++i) {
    const cv::Point2d& d = content.detected[i];
    if (!std::isfinite(d.x) || !std::isfinite(d.y)) continue;
    cv::circle(out, fixed(d), radius << kShift, green, thickness, cv::LINE_AA, kShift);
    if (i < content.predicted.size() && std::isfinite(content.predicted[i].x)) {
      const cv::Point2d tip = d + content.scale * (content.predicted[i] - d);
      cv::line(out, fixed(d), fixed(tip), red, thickness, cv::LINE_AA, kShift);
    }
  }
  std::vector<std::string> lines = content.caption;
  char buf[96];
  std::snprintf(buf, sizeof buf, "residuals drawn x%g (detected -> model)", content.scale);
  if (!content.predicted.empty()) lines.emplace_back(buf);
  const double font = std::max(0.45, size / 1400.0);
  const int font_thick = std::max(1, static_cast<int>(std::lround(font * 1.5)));
  int y = 0;
  for (const std::string& text : lines) {
    int baseline = 0;
    const cv::Size ts =
        cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, font_thick, &baseline);
    y += ts.height + baseline + 4;
    cv::rectangle(out, cv::Point(4, y - ts.height - 4), cv::Point(12 + ts.width, y + baseline),
                  cv::Scalar(0, 0, 0), cv::FILLED);
    cv::putText(out, text, cv::Point(8, y), cv::FONT_HERSHEY_SIMPLEX, font,
                content.highlight ? red : yellow, font_thick, cv::LINE_AA);
  }
  return out;
}

}  // namespace ldc

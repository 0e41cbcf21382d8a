// SPDX-License-Identifier: Apache-2.0
// Residual-vs-radius figure (PNG) of a line-straightness calibration, drawn with OpenCV.
#include "calib/residual_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "host/util/chart.h"
#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace {

const cv::Scalar kBlack(0, 0, 0), kGrid(225, 225, 225), kDot(180, 90, 20), kMax(40, 40, 200),
    kMean(40, 150, 40);

void draw_panel(cv::Mat& img, const cv::Rect& area, const FamilyResiduals& fam,
                const std::string& name, double ymax, double xmax) {
  const int left = 80, right = 20, top = 34, bottom = 46;
  const cv::Rect plot(area.x + left, area.y + top, area.width - left - right,
                      area.height - top - bottom);
  const double xstep = chart_nice_step(xmax, 8), ystep = chart_nice_step(ymax, 5);
  auto px = [&](double r) { return plot.x + static_cast<int>(std::lround(r / xmax * plot.width)); };
  auto py = [&](double v) {
    return plot.y + plot.height - static_cast<int>(std::lround(v / ymax * plot.height));
  };
  for (double x = 0; x <= xmax + 1e-9; x += xstep) {
    cv::line(img, {px(x), plot.y}, {px(x), plot.y + plot.height}, kGrid, 1);
    const std::string t = chart_number(x, chart_decimals(xstep));
    const cv::Size ts = chart_text_size(t, 0.45);
    chart_text(img, t, {px(x) - ts.width / 2, plot.y + plot.height + 18}, 0.45, kBlack, 1,
               cv::LINE_AA);
  }
  for (double y = 0; y <= ymax + 1e-12; y += ystep) {
    cv::line(img, {plot.x, py(y)}, {plot.x + plot.width, py(y)}, kGrid, 1);
    const std::string t = chart_number(y, chart_decimals(ystep));
    const cv::Size ts = chart_text_size(t, 0.45);
    chart_text(img, t, {plot.x - ts.width - 6, py(y) + ts.height / 2}, 0.45, kBlack, 1,
               cv::LINE_AA);
  }
  for (const auto& p : fam.points) {
    const double v = std::min(p.residual, ymax);
    cv::circle(img, {px(std::min(p.radius, xmax)), py(v)}, 1, kDot, cv::FILLED, cv::LINE_8);
  }
  if (fam.all.count > 0) {
    cv::line(img, {plot.x, py(std::min(fam.all.max, ymax))},
             {plot.x + plot.width, py(std::min(fam.all.max, ymax))}, kMax, 1, cv::LINE_AA);
    cv::line(img, {plot.x, py(fam.all.mean)}, {plot.x + plot.width, py(fam.all.mean)}, kMean, 1,
             cv::LINE_AA);
  }
  cv::rectangle(img, plot, kBlack, 1);
  const std::string caption = name + " lines: " + std::to_string(fam.lines.size()) + " lines, " +
                              std::to_string(fam.all.count) + " dots; residual max " +
                              chart_number(fam.all.max, 3) + " (red), mean " +
                              chart_number(fam.all.mean, 3) + " (green), rms " +
                              chart_number(fam.all.rms, 3) + " px";
  chart_text(img, caption, {plot.x, area.y + 22}, 0.5, kBlack, 1, cv::LINE_AA);
  chart_text(img, "radius from the centre of distortion (px)",
             {plot.x + plot.width / 2 - 170, area.y + area.height - 8}, 0.45, kBlack, 1,
             cv::LINE_AA);
  chart_text(img, "px", {area.x + 8, plot.y + plot.height / 2}, 0.45, kBlack, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat render_residual_plot(const Residuals& residuals, const std::string& title,
                             const ResidualPlotOptions& options) {
  const int title_h = 40;
  const int w = std::max(400, options.width), ph = std::max(200, options.panel_height);
  cv::Mat img(title_h + 2 * ph, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double ymax = options.max_residual, xmax = options.max_radius;
  if (!(ymax > 0)) {
    ymax = std::max(residuals.horizontal.all.max, residuals.vertical.all.max);
    ymax = ymax > 0 ? ymax * 1.1 : 1.0;
  }
  if (!(xmax > 0)) {
    for (const auto* f : {&residuals.horizontal, &residuals.vertical}) {
      for (const auto& p : f->points) xmax = std::max(xmax, p.radius);
    }
    xmax = xmax > 0 ? xmax * 1.02 : 1.0;
  }
  chart_text(img, title, {20, 28}, 0.7, kBlack, 2, cv::LINE_AA);
  draw_panel(img, {0, title_h, w, ph}, residuals.horizontal, "horizontal", ymax, xmax);
  draw_panel(img, {0, title_h + ph, w, ph}, residuals.vertical, "vertical", ymax, xmax);
  return img;
}

void write_residual_plot(const Residuals& residuals, const std::string& title,
                         const std::string& path, const ResidualPlotOptions& options) {
  const cv::Mat img = render_residual_plot(residuals, title, options);
  atomic_write(path, [&](const std::string& tmp) {
    bool ok = false;
    try {
      ok = cv::imwrite(tmp, img);
    } catch (const cv::Exception& e) {
      throw Error(path + ": cannot write the residual plot (" + e.what() + ")", Error::kOutput);
    }
    if (!ok)
      throw Error(path + ": cannot write the residual plot (unsupported extension?)",
                  Error::kOutput);
  });
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Residual-vs-radius figure (PNG) of a line-straightness calibration, drawn with OpenCV.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "calib/radial_fit.h"

namespace ldc {

/// Figure layout.
struct ResidualPlotOptions {
  int width = 1200;         ///< px
  int panel_height = 420;   ///< px per family panel
  double max_residual = 0;  ///< y-axis top, px; 0 = automatic (from the largest residual)
  double max_radius = 0;    ///< x-axis right end, px; 0 = automatic
};

/// Two panels (horizontal lines above, vertical lines below): every dot's residual against its
/// distance from the centre of distortion, with max / mean / RMS in each panel's caption and the
/// figure title on top. 8-bit BGR.
cv::Mat render_residual_plot(const Residuals& residuals, const std::string& title,
                             const ResidualPlotOptions& options = {});

/// render_residual_plot written as a PNG through ldc::atomic_write.
void write_residual_plot(const Residuals& residuals, const std::string& title,
                         const std::string& path, const ResidualPlotOptions& options = {});

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Double-precision bilinear remap: the floating-point reference fixed-point results are judged by.
#pragma once

#include <opencv2/core.hpp>

#include "host/lens/dense_map.h"

namespace ldc {

/// Double-precision bilinear remap of `src` through `map`.
///
/// Source: CV_8U or CV_16U, 1 or 3 channels (CV_8UC1, CV_8UC3, CV_16UC1, CV_16UC3).
/// Result: map.height x map.width, CV_64FC(channels), unrounded (not clamped, not saturated).
///
/// Border rule (OpenCV INTER_LINEAR + BORDER_CONSTANT, without OpenCV's 1/32-px coordinate and
/// Q15 weight quantization):
///  - pixel centres are at integer coordinates, the source is [0, W-1] x [0, H-1];
///  - for the source position (x, y) of output pixel (u, v) the 2x2 window is
///    x0 = floor(x), y0 = floor(y), x1 = x0 + 1, y1 = y0 + 1, with fx = x - x0, fy = y - y0 and
///    out = (1-fx)(1-fy) p(x0,y0) + fx(1-fy) p(x1,y0) + (1-fx)fy p(x0,y1) + fx fy p(x1,y1);
///  - every tap outside [0, W-1] x [0, H-1] reads `border_value` (so a position just outside
///    blends image and border; one with x < -1, x >= W, y < -1 or y >= H gives border_value);
///  - a NaN or infinite map entry gives border_value in every channel.
/// Throws ldc::Error for an unsupported source type, an empty source, or a map whose x/y vectors
/// do not hold width * height entries.
cv::Mat reference_remap(const cv::Mat& src, const DenseMap& map, double border_value);

/// The correctly rounded integer image of a reference: round half up (floor(r + 0.5)), then
/// clamped to [0, max_value]. `depth` is CV_8U or CV_16U; max_value must fit in that depth.
/// This is what a bit-exact "correctly rounded" hardware output would be.
cv::Mat round_reference(const cv::Mat& ref, int depth, int max_value);

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Output geometry (default, size, camera, alpha) and the exact double-precision backward map.
#include "host/lens/backward_map.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "host/util/error.h"

namespace ldc {
namespace {

constexpr int kAlphaGrid = 65;  // samples per side of the source frame for the alpha rectangles

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

void check_camera(const CameraMatrix& k, const std::string& what) {
  if (!std::isfinite(k.fx) || !std::isfinite(k.fy) || !std::isfinite(k.cx) ||
      !std::isfinite(k.cy) || !(k.fx > 0) || !(k.fy > 0))
    throw Error(what + ": camera matrix fx=" + fmt(k.fx) + " fy=" + fmt(k.fy) + " cx=" + fmt(k.cx) +
                    " cy=" + fmt(k.cy) + " needs finite values and fx, fy > 0",
                Error::kUsage);
}

CameraMatrix default_camera(const LensModel& lens) {
  if (lens.kind == LensKind::kRadial) return CameraMatrix{1, 1, lens.xcenter, lens.ycenter};
  return lens.camera;
}

// cv::getOptimalNewCameraMatrix(centerPrincipalPoint=false) with the exact undistort_point: the
// source frame (its pixel grid 0..W x 0..H, as OpenCV samples it) is undistorted, the inscribed
// (alpha=0) and circumscribed (alpha=1) rectangles are mapped onto the output and interpolated.
CameraMatrix optimal_camera(const LensModel& lens, int out_w, int out_h, double alpha) {
  double ix0 = -DBL_MAX, ix1 = DBL_MAX, iy0 = -DBL_MAX, iy1 = DBL_MAX;
  double ox0 = DBL_MAX, ox1 = -DBL_MAX, oy0 = DBL_MAX, oy1 = -DBL_MAX;
  constexpr int n = kAlphaGrid;
  for (int gy = 0; gy < n; ++gy) {
    for (int gx = 0; gx < n; ++gx) {
      const double sx = static_cast<double>(gx) * lens.image_width / (n - 1);
      const double sy = static_cast<double>(gy) * lens.image_height / (n - 1);
      double px = 0, py = 0;
      if (!undistort_point(lens, sx, sy, &px, &py)) {
        // A point with no undistorted position lies "at infinity" outward: it cannot narrow the
        // inscribed rectangle, but the circumscribed one (alpha > 0) cannot hold it.
        if (alpha > 0)
          throw Error("alpha " + fmt(alpha) + ": source pixel (" + fmt(sx) + ", " + fmt(sy) +
                          ") of lens " + describe_lens(lens) +
                          " has no undistorted position (beyond the model's valid range), so the "
                          "output cannot keep every source pixel; use --alpha 0 or --new-camera",
                      Error::kModel);
        continue;
      }
      ox0 = std::min(ox0, px);
      ox1 = std::max(ox1, px);
      oy0 = std::min(oy0, py);
      oy1 = std::max(oy1, py);
      if (gx == 0) ix0 = std::max(ix0, px);
      if (gx == n - 1) ix1 = std::min(ix1, px);
      if (gy == 0) iy0 = std::max(iy0, py);
      if (gy == n - 1) iy1 = std::min(iy1, py);
    }
  }
  if (!(ix1 > ix0) || !(iy1 > iy0) || ix0 == -DBL_MAX || iy0 == -DBL_MAX || ix1 == DBL_MAX ||
      iy1 == DBL_MAX)
    throw Error("alpha " + fmt(alpha) + ": lens " + describe_lens(lens) +
                    " leaves no valid inscribed rectangle of the " +
                    std::to_string(lens.image_width) + "x" + std::to_string(lens.image_height) +
                    " source image (does a whole edge of the frame lie beyond the model's valid "
                    "range, e.g. more than 90 degrees off axis?); use --new-camera",
                Error::kModel);
  const double fx0 = (out_w - 1) / (ix1 - ix0), fy0 = (out_h - 1) / (iy1 - iy0);
  const double cx0 = -fx0 * ix0, cy0 = -fy0 * iy0;
  double fx1 = fx0, fy1 = fy0, cx1 = cx0, cy1 = cy0;
  if (alpha > 0) {
    fx1 = (out_w - 1) / (ox1 - ox0);
    fy1 = (out_h - 1) / (oy1 - oy0);
    cx1 = -fx1 * ox0;
    cy1 = -fy1 * oy0;
  }
  return CameraMatrix{fx0 * (1 - alpha) + fx1 * alpha, fy0 * (1 - alpha) + fy1 * alpha,
                      cx0 * (1 - alpha) + cx1 * alpha, cy0 * (1 - alpha) + cy1 * alpha};
}

CameraMatrix opencv_optimal_camera(const LensModel& lens, int out_w, int out_h, double alpha) {
  const cv::Mat k = (cv::Mat_<double>(3, 3) << lens.camera.fx, 0, lens.camera.cx, 0, lens.camera.fy,
                     lens.camera.cy, 0, 0, 1);
  const cv::Mat d(1, 8, CV_64F, const_cast<double*>(lens.brown.data()));
  const cv::Mat nk =
      cv::getOptimalNewCameraMatrix(k, d, cv::Size(lens.image_width, lens.image_height), alpha,
                                    cv::Size(out_w, out_h), nullptr, false);
  return CameraMatrix{nk.at<double>(0, 0), nk.at<double>(1, 1), nk.at<double>(0, 2),
                      nk.at<double>(1, 2)};
}

// Undistorted radius in the model's units, as used by the error messages.
std::string radius_units(const LensModel& lens) {
  return lens.kind == LensKind::kRadial ? "px from the centre of distortion" : "normalized units";
}

}  // namespace

OutputGeometry make_output_geometry(const LensModel& lens, const GeometryOptions& options) {
  if (lens.image_width <= 0 || lens.image_height <= 0)
    throw Error("lens " + describe_lens(lens) +
                    ": the input image size is unknown (the lens file does not give it); pass "
                    "--in-size WxH",
                Error::kUsage);
  if (options.width.has_value() != options.height.has_value())
    throw Error("output size: give both width and height", Error::kUsage);
  OutputGeometry g;
  g.width = options.width.value_or(lens.image_width);
  g.height = options.height.value_or(lens.image_height);
  if (g.width <= 0 || g.height <= 0)
    throw Error("output size " + std::to_string(g.width) + "x" + std::to_string(g.height) +
                    " must be positive",
                Error::kUsage);
  if (options.alpha && options.camera)
    throw Error("give either alpha or an explicit new camera matrix, not both", Error::kUsage);
  if (options.camera) {
    check_camera(*options.camera, "new camera matrix");
    g.camera = *options.camera;
  } else if (options.alpha) {
    const double alpha = *options.alpha;
    if (!(alpha >= 0 && alpha <= 1))
      throw Error("alpha " + fmt(alpha) + " is outside [0, 1]", Error::kUsage);
    if (lens.kind != LensKind::kRadial) check_camera(lens.camera, "lens " + describe_lens(lens));
    g.camera = lens.kind == LensKind::kBrown ? opencv_optimal_camera(lens, g.width, g.height, alpha)
                                             : optimal_camera(lens, g.width, g.height, alpha);
    check_camera(g.camera, "alpha " + fmt(alpha) + " for lens " + describe_lens(lens));
  } else {
    g.camera = default_camera(lens);
    check_camera(g.camera, "lens " + describe_lens(lens));
  }
  return g;
}

double max_undistorted_radius(const OutputGeometry& geometry) {
  // The farthest point of a rectangle from any point is one of its corners.
  double r = 0;
  for (int corner = 0; corner < 4; ++corner) {
    const double u = (corner & 1) ? geometry.width - 1 : 0;
    const double v = (corner & 2) ? geometry.height - 1 : 0;
    r = std::max(r, std::hypot((u - geometry.camera.cx) / geometry.camera.fx,
                               (v - geometry.camera.cy) / geometry.camera.fy));
  }
  return r;
}

DenseMap compute_backward_map(const LensModel& lens, const OutputGeometry& geometry,
                              const MapOptions& options) {
  if (geometry.width <= 0 || geometry.height <= 0)
    throw Error("output size " + std::to_string(geometry.width) + "x" +
                    std::to_string(geometry.height) + " must be positive",
                Error::kUsage);
  check_camera(geometry.camera, "output geometry");
  if (lens.kind == LensKind::kRadial && lens.radial.empty())
    throw Error("lens " + describe_lens(lens) + ": no radial coefficients", Error::kModel);
  const double needed = max_undistorted_radius(geometry);
  const MonotonicCheck check = check_monotonic(lens, needed);
  if (!check.ok && !options.clip_invalid)
    throw Error("lens model " + describe_lens(lens) + " is not one-to-one over the output: " +
                    check.detail + ". The largest valid radius is " +
                    fmt(check.largest_valid_radius) + " (" + radius_units(lens) +
                    ") but the output needs radius " + fmt(needed) + " (its corner pixels, " +
                    std::to_string(geometry.width) + "x" + std::to_string(geometry.height) +
                    " output). Use --clip to blank the output beyond radius " +
                    fmt(check.largest_valid_radius) +
                    ", or a narrower output (--alpha 0, --out-size, --new-camera)",
                Error::kModel);
  const double limit =
      check.ok ? std::numeric_limits<double>::infinity() : check.largest_valid_radius;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DenseMap map(geometry.width, geometry.height);
  const CameraMatrix& k = geometry.camera;
  for (int v = 0; v < geometry.height; ++v) {
    const double yn = (v - k.cy) / k.fy;
    for (int u = 0; u < geometry.width; ++u) {
      const double xn = (u - k.cx) / k.fx;
      const std::size_t i = map.index(u, v);
      double sx = nan, sy = nan;
      if (std::hypot(xn, yn) <= limit && !distort_point(lens, xn, yn, &sx, &sy)) {
        if (!options.clip_invalid)
          throw Error("lens model " + describe_lens(lens) + " is undefined at output pixel (" +
                          std::to_string(u) + ", " + std::to_string(v) + ") (undistorted radius " +
                          fmt(std::hypot(xn, yn)) + " " + radius_units(lens) +
                          "); use --clip to blank such pixels",
                      Error::kModel);
        sx = nan;
        sy = nan;
      }
      map.x[i] = sx;
      map.y[i] = sy;
    }
  }
  return map;
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Synthetic calibration targets seen through a lens: analytic, anti-aliased, with ground truth.
#include "calib/target_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "host/util/error.h"

namespace ldc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Largest misfit of the per-pixel Taylor model at the 3x3 lattice diagonals, relative to the
/// local scale |J_x| + |J_y|; beyond it the pixel's sub-samples are mapped exactly.
constexpr double kTaylorTolerance = 1e-4;

/// Coverage of the inside (t < 0) of an edge at signed distance t, box-filtered over a
/// footprint of width w across the edge. w <= 0 is a point sample.
double ramp(double t, double w) {
  if (w <= 0) return t < 0 ? 1.0 : (t > 0 ? 0.0 : 0.5);
  return std::clamp(0.5 - t / w, 0.0, 1.0);
}

/// Everything render_target needs per sample, fixed for one spec.
class PlaneMapper {
 public:
  explicit PlaneMapper(const TargetSpec& spec)
      : spec_(spec), cos_(std::cos(spec.angle_rad)), sin_(std::sin(spec.angle_rad)) {
    const cv::Matx33d h = spec.homography ? *spec.homography : cv::Matx33d::eye();
    if (std::abs(cv::determinant(h)) < 1e-300 || !std::isfinite(cv::determinant(h)))
      throw Error("render-target: the target homography is singular", Error::kUsage);
    hinv_ = h.inv();
    // The visible side of the plane: the side of the target centre.
    const cv::Vec3d centre = h * cv::Vec3d(spec.origin_x, spec.origin_y, 1.0);
    visible_sign_ = centre[2] >= 0 ? 1.0 : -1.0;
  }

  /// Undistorted pixel -> target coordinates (X, Y); false behind the camera.
  bool to_target(double u, double v, double* x, double* y) const {
    const double qx = hinv_(0, 0) * u + hinv_(0, 1) * v + hinv_(0, 2);
    const double qy = hinv_(1, 0) * u + hinv_(1, 1) * v + hinv_(1, 2);
    const double w = hinv_(2, 0) * u + hinv_(2, 1) * v + hinv_(2, 2);
    if (!(w * visible_sign_ > 0)) return false;
    const double px = qx / w - spec_.origin_x;
    const double py = qy / w - spec_.origin_y;
    *x = cos_ * px + sin_ * py;
    *y = -sin_ * px + cos_ * py;
    return std::isfinite(*x) && std::isfinite(*y);
  }

  /// Jacobian d(X, Y)/d(u, v) at an undistorted pixel (row-major 2x2).
  cv::Matx22d jacobian(double u, double v) const {
    const double qx = hinv_(0, 0) * u + hinv_(0, 1) * v + hinv_(0, 2);
    const double qy = hinv_(1, 0) * u + hinv_(1, 1) * v + hinv_(1, 2);
    const double w = hinv_(2, 0) * u + hinv_(2, 1) * v + hinv_(2, 2);
    const double ax = qx / w, ay = qy / w;
    const cv::Matx22d dq((hinv_(0, 0) - ax * hinv_(2, 0)) / w, (hinv_(0, 1) - ax * hinv_(2, 1)) / w,
                         (hinv_(1, 0) - ay * hinv_(2, 0)) / w,
                         (hinv_(1, 1) - ay * hinv_(2, 1)) / w);
    const cv::Matx22d rot(cos_, sin_, -sin_, cos_);
    return rot * dq;
  }

 private:
  const TargetSpec& spec_;
  double cos_, sin_;
  cv::Matx33d hinv_;
  double visible_sign_ = 1;
};

/// Feature coverage (1 = feature colour) of the target at (X, Y); wx, wy are the sample
/// footprint widths along X and Y, `f` the footprint matrix (for the dot normal).
double coverage(const TargetSpec& s, double x, double y, const cv::Matx22d& f) {
  const double p = s.pitch_px;
  const double wx = std::abs(f(0, 0)) + std::abs(f(0, 1));
  const double wy = std::abs(f(1, 0)) + std::abs(f(1, 1));
  switch (s.kind) {
    case TargetSpec::kChessboard: {
      const double bx = x + 0.5 * (s.cols + 1) * p;  // board coordinates, 0 at the -X edge
      const double by = y + 0.5 * (s.rows + 1) * p;
      const double mask_x = ramp(std::max(-bx, bx - (s.cols + 1) * p), wx);
      const double mask_y = ramp(std::max(-by, by - (s.rows + 1) * p), wy);
      if (mask_x <= 0 || mask_y <= 0) return 0;
      const double ix = std::floor(bx / p), iy = std::floor(by / p);
      const double fx = bx / p - ix, fy = by / p - iy;
      const double dx = std::min(fx, 1 - fx) * p, dy = std::min(fy, 1 - fy) * p;
      const bool even_x = (static_cast<long long>(ix) & 1) == 0;  // two's complement: -1 is odd
      const bool even_y = (static_cast<long long>(iy) & 1) == 0;
      const double a = ramp(even_x ? -dx : dx, wx);  // soft "column index even"
      const double b = ramp(even_y ? -dy : dy, wy);  // soft "row index even"
      return mask_x * mask_y * (a * b + (1 - a) * (1 - b));
    }
    case TargetSpec::kDots: {
      const double cx = std::clamp(std::round(x / p + 0.5 * (s.cols - 1)), 0.0, s.cols - 1.0);
      const double cy = std::clamp(std::round(y / p + 0.5 * (s.rows - 1)), 0.0, s.rows - 1.0);
      const double ex = x - (cx - 0.5 * (s.cols - 1)) * p;
      const double ey = y - (cy - 0.5 * (s.rows - 1)) * p;
      const double dist = std::hypot(ex, ey);
      double w = wx;
      if (dist > 0) {
        const double nx = ex / dist, ny = ey / dist;
        w = std::abs(f(0, 0) * nx + f(1, 0) * ny) + std::abs(f(0, 1) * nx + f(1, 1) * ny);
      }
      return ramp(dist - s.feature_px, w);
    }
    case TargetSpec::kLines: {
      const double half = 0.5 * s.feature_px;
      const double cx = std::clamp(std::round(x / p + 0.5 * (s.cols - 1)), 0.0, s.cols - 1.0);
      const double cy = std::clamp(std::round(y / p + 0.5 * (s.rows - 1)), 0.0, s.rows - 1.0);
      const double dx = std::abs(x - (cx - 0.5 * (s.cols - 1)) * p) - half;
      const double dy = std::abs(y - (cy - 0.5 * (s.rows - 1)) * p) - half;
      const double vertical = ramp(dx, wx) * ramp(std::abs(y) - 0.5 * s.rows * p, wy);
      const double horizontal = ramp(dy, wy) * ramp(std::abs(x) - 0.5 * s.cols * p, wx);
      return 1 - (1 - vertical) * (1 - horizontal);
    }
  }
  return 0;
}

void check_spec(const TargetSpec& spec) {
  if (spec.cols < 1 || spec.rows < 1)
    throw Error("render-target: cols and rows must be >= 1 (got " + std::to_string(spec.cols) +
                    "x" + std::to_string(spec.rows) + ")",
                Error::kUsage);
  if (!(spec.pitch_px > 0)) throw Error("render-target: pitch must be > 0", Error::kUsage);
  if (spec.kind != TargetSpec::kChessboard && !(spec.feature_px > 0))
    throw Error("render-target: feature size (dot radius / line width) must be > 0", Error::kUsage);
}

}  // namespace

cv::Point2d normalized_to_undistorted_pixel(const LensModel& lens, double xn, double yn) {
  if (lens.kind == LensKind::kRadial) return {lens.xcenter + xn, lens.ycenter + yn};
  return {lens.camera.fx * xn + lens.camera.cx, lens.camera.fy * yn + lens.camera.cy};
}

cv::Point2d undistorted_pixel_to_normalized(const LensModel& lens, double u, double v) {
  if (lens.kind == LensKind::kRadial) return {u - lens.xcenter, v - lens.ycenter};
  return {(u - lens.camera.cx) / lens.camera.fx, (v - lens.camera.cy) / lens.camera.fy};
}

cv::Matx33d make_pose_homography(const CameraMatrix& camera, const cv::Vec3d& rvec,
                                 const cv::Vec3d& tvec, double metres_per_px) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  const cv::Matx33d rt(r(0, 0) * metres_per_px, r(0, 1) * metres_per_px, tvec[0],
                       r(1, 0) * metres_per_px, r(1, 1) * metres_per_px, tvec[1],
                       r(2, 0) * metres_per_px, r(2, 1) * metres_per_px, tvec[2]);
  return k * rt;
}

std::vector<cv::Point2d> target_features_undistorted(const TargetSpec& spec) {
  check_spec(spec);
  const cv::Matx33d h = spec.homography ? *spec.homography : cv::Matx33d::eye();
  const cv::Vec3d centre = h * cv::Vec3d(spec.origin_x, spec.origin_y, 1.0);
  const double visible_sign = centre[2] >= 0 ? 1.0 : -1.0;
  const double c = std::cos(spec.angle_rad), s = std::sin(spec.angle_rad);
  std::vector<cv::Point2d> out;
  out.reserve(static_cast<std::size_t>(spec.cols) * static_cast<std::size_t>(spec.rows));
  for (int r = 0; r < spec.rows; ++r) {
    for (int col = 0; col < spec.cols; ++col) {
      const double x = (col - 0.5 * (spec.cols - 1)) * spec.pitch_px;
      const double y = (r - 0.5 * (spec.rows - 1)) * spec.pitch_px;
      const cv::Vec3d p =
          h * cv::Vec3d(spec.origin_x + c * x - s * y, spec.origin_y + s * x + c * y, 1.0);
      if (!(p[2] * visible_sign > 0)) {
        out.emplace_back(kNaN, kNaN);
      } else {
        out.emplace_back(p[0] / p[2], p[1] / p[2]);
      }
    }
  }
  return out;
}

std::vector<cv::Point2d> target_features_distorted(const TargetSpec& spec, const LensModel& lens) {
  std::vector<cv::Point2d> out = target_features_undistorted(spec);
  for (cv::Point2d& p : out) {
    if (!std::isfinite(p.x)) continue;
    const cv::Point2d n = undistorted_pixel_to_normalized(lens, p.x, p.y);
    double sx = 0, sy = 0;
    if (distort_point(lens, n.x, n.y, &sx, &sy) && std::isfinite(sx) && std::isfinite(sy)) {
      p = {sx, sy};
    } else {
      p = {kNaN, kNaN};
    }
  }
  return out;
}

cv::Mat render_target(const TargetSpec& spec, const LensModel& lens, int width, int height,
                      const RenderOptions& options, std::uint64_t* seed_used) {
  check_spec(spec);
  if (width < 1 || height < 1)
    throw Error("render-target: image size must be positive (got " + std::to_string(width) + "x" +
                    std::to_string(height) + ")",
                Error::kUsage);
  if (options.supersample < 1 || options.supersample > 16)
    throw Error("render-target: supersample must be in 1..16", Error::kUsage);
  if (options.blur_sigma < 0 || options.noise_sigma < 0)
    throw Error("render-target: blur and noise sigma must be >= 0", Error::kUsage);
  const PlaneMapper mapper(spec);

  // Exact undistorted pixel positions on the pixel-centre lattice, with a one-pixel ring.
  const int lw = width + 2, lh = height + 2;
  std::vector<cv::Point2d> lattice(static_cast<std::size_t>(lw) * static_cast<std::size_t>(lh));
  std::vector<unsigned char> lattice_ok(lattice.size(), 0);
  auto undistort_px = [&](double sx, double sy, cv::Point2d* u) {
    double xn = 0, yn = 0;
    if (!undistort_point(lens, sx, sy, &xn, &yn) || !std::isfinite(xn) || !std::isfinite(yn))
      return false;
    *u = normalized_to_undistorted_pixel(lens, xn, yn);
    return true;
  };
  for (int ly = 0; ly < lh; ++ly) {
    for (int lx = 0; lx < lw; ++lx) {
      const std::size_t i = static_cast<std::size_t>(ly) * static_cast<std::size_t>(lw) +
                            static_cast<std::size_t>(lx);
      lattice_ok[i] = undistort_px(lx - 1.0, ly - 1.0, &lattice[i]) ? 1 : 0;
    }
  }
  auto at = [&](int x, int y) -> const cv::Point2d& {
    return lattice[static_cast<std::size_t>(y + 1) * static_cast<std::size_t>(lw) +
                   static_cast<std::size_t>(x + 1)];
  };
  auto ok = [&](int x, int y) {
    return lattice_ok[static_cast<std::size_t>(y + 1) * static_cast<std::size_t>(lw) +
                      static_cast<std::size_t>(x + 1)] != 0;
  };

  const double fg = spec.bright_features ? options.bright_level : options.dark_level;
  const double bg = spec.bright_features ? options.dark_level : options.bright_level;
  const int ss = options.supersample;
  const double step = 1.0 / ss;
  const double samples = static_cast<double>(ss) * ss;
  cv::Mat image(height, width, CV_64FC1);
  for (int y = 0; y < height; ++y) {
    double* row = image.ptr<double>(y);
    for (int x = 0; x < width; ++x) {
      bool smooth = true;
      for (int dy = -1; dy <= 1 && smooth; ++dy)
        for (int dx = -1; dx <= 1 && smooth; ++dx) smooth = ok(x + dx, y + dy);
      double sum = 0;
      cv::Matx22d foot = cv::Matx22d::zeros();  // zero footprint = point sampling
      cv::Point2d c, jx, jy, hxx, hyy, hxy;
      bool taylor = false;
      if (smooth) {
        // Second-order Taylor model of distorted -> undistorted pixel around the centre. It
        // reproduces the 3x3 lattice except at the diagonals; the misfit there bounds the
        // non-quadratic part (8x smaller at the sub-samples, |offset| <= 1/2).
        c = at(x, y);
        jx = 0.5 * (at(x + 1, y) - at(x - 1, y));
        jy = 0.5 * (at(x, y + 1) - at(x, y - 1));
        hxx = at(x + 1, y) - 2.0 * c + at(x - 1, y);
        hyy = at(x, y + 1) - 2.0 * c + at(x, y - 1);
        hxy = 0.25 * (at(x + 1, y + 1) - at(x + 1, y - 1) - at(x - 1, y + 1) + at(x - 1, y - 1));
        double misfit = 0;
        for (int dy = -1; dy <= 1; dy += 2) {
          for (int dx = -1; dx <= 1; dx += 2) {
            const cv::Point2d model =
                c + dx * jx + dy * jy + 0.5 * hxx + (dx * dy) * hxy + 0.5 * hyy;
            misfit = std::max(misfit, cv::norm(model - at(x + dx, y + dy)));
          }
        }
        taylor = misfit <= kTaylorTolerance * (cv::norm(jx) + cv::norm(jy));
        const cv::Matx22d jlens(jx.x, jy.x, jx.y, jy.y);
        foot = mapper.jacobian(c.x, c.y) * jlens * step;
        for (int k = 0; k < 4; ++k)
          if (!std::isfinite(foot.val[k])) foot = cv::Matx22d::zeros();  // at the horizon
      }
      for (int sy = 0; sy < ss; ++sy) {
        const double oy = (sy + 0.5) * step - 0.5;
        for (int sx = 0; sx < ss; ++sx) {
          const double ox = (sx + 0.5) * step - 0.5;
          cv::Point2d u;
          if (taylor) {
            u = c + ox * jx + oy * jy + (0.5 * ox * ox) * hxx + (ox * oy) * hxy +
                (0.5 * oy * oy) * hyy;
          } else if (!undistort_px(x + ox, y + oy, &u)) {
            continue;  // lens undefined here: background
          }
          double tx = 0, ty = 0;
          if (mapper.to_target(u.x, u.y, &tx, &ty)) sum += coverage(spec, tx, ty, foot);
        }
      }
      const double cov = sum / samples;
      row[x] = bg + (fg - bg) * cov;
    }
  }

  if (options.blur_sigma > 0) cv::GaussianBlur(image, image, cv::Size(0, 0), options.blur_sigma);
  std::uint64_t seed = options.seed;
  if (seed == 0) {
    std::random_device rd;
    seed = (static_cast<std::uint64_t>(rd()) << 32) ^ static_cast<std::uint64_t>(rd());
    if (seed == 0) seed = 1;
  }
  if (seed_used) *seed_used = seed;
  if (options.noise_sigma > 0) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, options.noise_sigma);
    for (int y = 0; y < height; ++y) {
      double* row = image.ptr<double>(y);
      for (int x = 0; x < width; ++x) row[x] += noise(rng);
    }
  }
  cv::Mat out;
  image.convertTo(out, CV_8UC1);  // rounds to nearest and saturates to 0..255
  return out;
}

}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Tests of the lens point maps, their Newton inverses and the fold / validity check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "host/lens/lens_model.h"
#include "host/util/error.h"

namespace ldc {
namespace {

LensModel brown(double fx, double fy, double cx, double cy, std::array<double, 8> k) {
  LensModel m;
  m.kind = LensKind::kBrown;
  m.camera = CameraMatrix{fx, fy, cx, cy};
  m.brown = k;
  m.rational = k[5] != 0 || k[6] != 0 || k[7] != 0;
  return m;
}

LensModel fisheye(double fx, double fy, double cx, double cy, std::array<double, 4> k) {
  LensModel m;
  m.kind = LensKind::kFisheye;
  m.camera = CameraMatrix{fx, fy, cx, cy};
  m.fisheye = k;
  return m;
}

LensModel radial(double xc, double yc, std::vector<double> k,
                 MapDirection dir = MapDirection::kUndistortedToDistorted) {
  LensModel m;
  m.kind = LensKind::kRadial;
  m.direction = dir;
  m.xcenter = xc;
  m.ycenter = yc;
  m.radial = std::move(k);
  return m;
}

TEST(LensModelDistort, BrownHandComputed) {
  // x=0.5, y=0.25: r2 = 0.3125, kr = 1 - 0.3*0.3125 + 0.1*0.09765625 = 0.916015625
  // x' = 0.5*kr + 2*0.001*0.125 + (-0.002)*(0.3125 + 2*0.25) = 0.4566328125
  // y' = 0.25*kr + 0.001*(0.3125 + 2*0.0625) + 2*(-0.002)*0.125 = 0.22894140625
  // u = 1000 x' + 959.5 = 1416.1328125, v = 1000 y' + 539.5 = 768.44140625
  const LensModel m = brown(1000, 1000, 959.5, 539.5, {-0.3, 0.1, 0.001, -0.002, 0, 0, 0, 0});
  double u = 0, v = 0;
  ASSERT_TRUE(distort_point(m, 0.5, 0.25, &u, &v));
  EXPECT_NEAR(u, 1416.1328125, 1e-9);
  EXPECT_NEAR(v, 768.44140625, 1e-9);
  ASSERT_TRUE(distort_point(m, 0, 0, &u, &v));
  EXPECT_DOUBLE_EQ(u, 959.5);
  EXPECT_DOUBLE_EQ(v, 539.5);
}

TEST(LensModelDistort, RationalHandComputed) {
  // x=0.5, y=0, k1=0.1, k4=0.2: kr = (1 + 0.025) / (1 + 0.05) = 1.025/1.05; u = 100*0.5*kr
  // = 1025/21 = 48.80952380952381
  const LensModel m = brown(100, 100, 0, 0, {0.1, 0, 0, 0, 0, 0.2, 0, 0});
  double u = 0, v = 0;
  ASSERT_TRUE(distort_point(m, 0.5, 0, &u, &v));
  EXPECT_NEAR(u, 48.80952380952381, 1e-12);
  EXPECT_NEAR(v, 0, 1e-15);
}

TEST(LensModelDistort, RationalDenominatorNonPositiveIsUndefined) {
  // 1 + k4 r^2 with k4 = -1 is 0 at r = 1 and negative beyond.
  const LensModel m = brown(100, 100, 0, 0, {0, 0, 0, 0, 0, -1, 0, 0});
  double u = 0, v = 0;
  EXPECT_TRUE(distort_point(m, 0.99, 0, &u, &v));
  EXPECT_FALSE(distort_point(m, 1.0, 0, &u, &v));
  EXPECT_FALSE(distort_point(m, 0, 1.5, &u, &v));
}

TEST(LensModelDistort, FisheyeHandComputed) {
  // x=1: theta = atan(1) = pi/4, theta_d = theta (1 + 0.1 theta^2) = 0.8338454707104168
  LensModel m = fisheye(1, 1, 0, 0, {0.1, 0, 0, 0});
  double u = 0, v = 0;
  ASSERT_TRUE(distort_point(m, 1, 0, &u, &v));
  EXPECT_NEAR(u, 0.8338454707104168, 1e-15);
  EXPECT_NEAR(v, 0, 1e-15);
  // x=0.3, y=0.4 (r=0.5), theta = 0.4636476090008061, k = (0.1, -0.05, 0.01, -0.002):
  // theta_d = 0.4725873814999138, scale = theta_d / 0.5; u = 300*0.3*scale + 640, v = 300*0.4*scale
  // + 480
  m = fisheye(300, 300, 640, 480, {0.1, -0.05, 0.01, -0.002});
  ASSERT_TRUE(distort_point(m, 0.3, 0.4, &u, &v));
  EXPECT_NEAR(u, 725.0657286699845, 1e-10);
  EXPECT_NEAR(v, 593.4209715599793, 1e-10);
  ASSERT_TRUE(distort_point(m, 0, 0, &u, &v));  // scale 1 at r = 0
  EXPECT_DOUBLE_EQ(u, 640);
  EXPECT_DOUBLE_EQ(v, 480);
}

TEST(LensModelDistort, RadialBackwardHandComputed) {
  // CoD (100, 50), k = [1, -1e-4, 2e-7]; undistorted offset (60, 80), r = 100:
  // factor = 1 - 1e-4*100 + 2e-7*100^2 = 1 - 0.01 + 0.002 = 0.992; source = (100 + 59.52, 50
  // + 79.36)
  const LensModel m = radial(100, 50, {1.0, -1e-4, 2e-7});
  double u = 0, v = 0;
  ASSERT_TRUE(distort_point(m, 60, 80, &u, &v));
  EXPECT_NEAR(u, 159.52, 1e-12);
  EXPECT_NEAR(v, 129.36, 1e-12);
}

TEST(LensModelDistort, RadialDiscorpyCoefDot05HandComputed) {
  // coef_dot_05.txt; offset (60, 80), r = 100:
  // factor = 1.00227490554 - 2.99523692178e-3 + 8.99519088e-4 - 1.57066461911e-4
  //          + 8.08880211618e-6 = 1.00003021004642518
  // source = (588.692801577 + 60 factor, 462.092631791 + 80 factor)
  //        = (648.69461417978551, 542.09504859471401)
  const LensModel m = radial(
      588.692801577, 462.092631791,
      {1.00227490554, -2.99523692178e-05, 8.99519088e-08, -1.57066461911e-10, 8.08880211618e-14});
  double u = 0, v = 0;
  ASSERT_TRUE(distort_point(m, 60, 80, &u, &v));
  EXPECT_NEAR(u, 648.69461417978551, 1e-9);
  EXPECT_NEAR(v, 542.09504859471401, 1e-9);
}

TEST(LensModelDistort, RadialForwardInvertedPerPoint) {
  // Forward model r_u = r_d (1 + 1e-4 r_d): r_d = 100 gives r_u = 101. So the undistorted offset
  // (60.6, 80.8) (r_u = 101) comes from the source offset (60, 80): pixel (160, 130) for CoD (100,
  // 50).
  const LensModel m = radial(100, 50, {1.0, 1e-4}, MapDirection::kDistortedToUndistorted);
  double u = 0, v = 0;
  ASSERT_TRUE(distort_point(m, 60.6, 80.8, &u, &v));
  EXPECT_NEAR(u, 160, 1e-9);
  EXPECT_NEAR(v, 130, 1e-9);
  ASSERT_TRUE(distort_point(m, 0, 0, &u, &v));
  EXPECT_DOUBLE_EQ(u, 100);
  EXPECT_DOUBLE_EQ(v, 50);
  double xn = 0, yn = 0;  // and the direct direction for undistort_point
  ASSERT_TRUE(undistort_point(m, 160, 130, &xn, &yn));
  EXPECT_NEAR(xn, 60.6, 1e-12);
  EXPECT_NEAR(yn, 80.8, 1e-12);
}

TEST(LensModelDistort, RadialForwardBeyondFoldFails) {
  // r_u = r_d - 1e-6 r_d^3 peaks at r_u = 384.9001794597505: larger radii have no source.
  const LensModel m = radial(0, 0, {1.0, 0, -1e-6}, MapDirection::kDistortedToUndistorted);
  double u = 0, v = 0;
  EXPECT_TRUE(distort_point(m, 380, 0, &u, &v));
  EXPECT_FALSE(distort_point(m, 390, 0, &u, &v));
}

// Round trip undistort(distort(p)) = p over a grid of each model; seeded, printed.
void expect_round_trip(const LensModel& m, double extent, double tol) {
  const unsigned seed = 12345;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-extent, extent);
  for (int i = 0; i < 2000; ++i) {
    const double x = d(rng), y = d(rng);
    double u = 0, v = 0, xb = 0, yb = 0;
    ASSERT_TRUE(distort_point(m, x, y, &u, &v)) << "seed " << seed << " point " << x << "," << y;
    ASSERT_TRUE(undistort_point(m, u, v, &xb, &yb))
        << "seed " << seed << " " << describe_lens(m) << " point " << x << "," << y;
    EXPECT_NEAR(xb, x, tol) << "seed " << seed << " " << describe_lens(m);
    EXPECT_NEAR(yb, y, tol) << "seed " << seed << " " << describe_lens(m);
  }
}

TEST(LensModelUndistort, RoundTripEveryKind) {
  expect_round_trip(brown(1000, 1000, 959.5, 539.5, {-0.3, 0.1, 0.001, -0.002, 0, 0, 0, 0}), 0.7,
                    1e-11);
  expect_round_trip(
      brown(535.9, 535.9, 342.3, 235.6, {-0.2664, -0.0386, 0.00178, -0.00028, 0.2384, 0, 0, 0}),
      0.6, 1e-11);
  expect_round_trip(brown(800, 810, 640, 480, {0.3, 0.05, 0, 0, 0.01, 0.1, 0.02, 0.001}), 0.8,
                    1e-11);
  expect_round_trip(fisheye(300, 300, 640, 480, {0.1, -0.05, 0.01, -0.002}), 2.5, 1e-10);
  expect_round_trip(radial(588.69, 462.09,
                           {1.00227490554, -2.99523692178e-05, 8.99519088e-08, -1.57066461911e-10,
                            8.08880211618e-14}),
                    400, 1e-8);
  expect_round_trip(radial(100, 50, {1.0, 1e-4}, MapDirection::kDistortedToUndistorted), 500, 1e-8);
}

TEST(LensModelUndistort, FisheyeBeyondNinetyDegreesFails) {
  // With k = 0, theta_d = theta; theta_d >= pi/2 (normalized distorted radius) is behind the
  // camera.
  const LensModel m = fisheye(100, 100, 0, 0, {0, 0, 0, 0});
  double xn = 0, yn = 0;
  EXPECT_TRUE(undistort_point(m, 150, 0, &xn, &yn));
  EXPECT_NEAR(xn, std::tan(1.5), 1e-9);
  EXPECT_FALSE(undistort_point(m, 160, 0, &xn, &yn));
}

TEST(LensModelMonotonic, BrownFoldRadius) {
  // r_d = r - 0.3 r^3 has d/dr = 1 - 0.9 r^2 = 0 at r = 1/sqrt(0.9) = 1.0540925533894598.
  const LensModel m = brown(1000, 1000, 959.5, 539.5, {-0.3, 0, 0, 0, 0, 0, 0, 0});
  const MonotonicCheck ok = check_monotonic(m, 1.0);
  EXPECT_TRUE(ok.ok);
  EXPECT_EQ(ok.largest_valid_radius, 1.0);
  EXPECT_TRUE(ok.detail.empty());
  const MonotonicCheck bad = check_monotonic(m, 1.2);
  EXPECT_FALSE(bad.ok);
  EXPECT_DOUBLE_EQ(bad.max_radius_used, 1.2);
  EXPECT_NEAR(bad.largest_valid_radius, 1.0540925533894598, 1e-12);
  EXPECT_NE(bad.detail.find("stops increasing"), std::string::npos) << bad.detail;
}

TEST(LensModelMonotonic, BarrelWithK2IsMonotonic) {
  // 1 - 0.9 r^2 + 0.5 r^4 has no real root: monotonic everywhere.
  const LensModel m = brown(1000, 1000, 959.5, 539.5, {-0.3, 0.1, 0, 0, 0, 0, 0, 0});
  EXPECT_TRUE(check_monotonic(m, 10).ok);
}

TEST(LensModelMonotonic, RationalDenominatorRoot) {
  // 1 + k4 r^2 with k4 = -0.5 reaches 0 at r = sqrt(2) = 1.4142135623730951.
  const LensModel m = brown(500, 500, 959.5, 539.5, {0, 0, 0, 0, 0, -0.5, 0, 0});
  const MonotonicCheck c = check_monotonic(m, 2.2);
  EXPECT_FALSE(c.ok);
  EXPECT_NEAR(c.largest_valid_radius, 1.4142135623730951, 1e-12);
  EXPECT_NE(c.detail.find("denominator"), std::string::npos) << c.detail;
}

TEST(LensModelMonotonic, FisheyeThetaFold) {
  // theta_d' = 1 - 0.6 theta^2 = 0 at theta = 1/sqrt(0.6) = 1.2909944487358056 rad,
  // normalized radius tan(1.2909944487358056) = 3.4801996880611052.
  const LensModel m = fisheye(200, 200, 639.5, 479.5, {-0.2, 0, 0, 0});
  EXPECT_TRUE(check_monotonic(m, 3.4).ok);
  const MonotonicCheck c = check_monotonic(m, 4.0);
  EXPECT_FALSE(c.ok);
  EXPECT_NEAR(c.largest_valid_radius, 3.4801996880611052, 1e-9);
  EXPECT_NE(c.detail.find("1.290994449"), std::string::npos) << c.detail;
}

TEST(LensModelMonotonic, RadialBackwardFold) {
  // r_d = r - 1e-6 r^3: derivative 1 - 3e-6 r^2 = 0 at r = sqrt(1/3e-6) = 577.3502691896257 px.
  const LensModel m = radial(640, 480, {1.0, 0, -1e-6});
  const MonotonicCheck c = check_monotonic(m, 800);
  EXPECT_FALSE(c.ok);
  EXPECT_NEAR(c.largest_valid_radius, 577.3502691896257, 1e-9);
  EXPECT_TRUE(check_monotonic(m, 577).ok);
}

TEST(LensModelMonotonic, RadialForwardFold) {
  // r_u = r_d - 1e-6 r_d^3 peaks at r_d = 577.35..., r_u = 384.9001794597505 px.
  const LensModel m = radial(640, 480, {1.0, 0, -1e-6}, MapDirection::kDistortedToUndistorted);
  const MonotonicCheck c = check_monotonic(m, 800);
  EXPECT_FALSE(c.ok);
  EXPECT_NEAR(c.largest_valid_radius, 384.9001794597505, 1e-9);
  EXPECT_TRUE(check_monotonic(m, 384).ok);
}

TEST(LensModelMonotonic, RadialNegativeK0FailsAtZero) {
  const LensModel m = radial(0, 0, {-1.0, 0.001});
  const MonotonicCheck c = check_monotonic(m, 10);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.largest_valid_radius, 0);
}

TEST(LensModelMonotonic, RejectsBadRadius) {
  const LensModel m = radial(0, 0, {1.0});
  EXPECT_THROW(check_monotonic(m, -1), Error);
  EXPECT_THROW(check_monotonic(m, std::nan("")), Error);
}

TEST(LensModelNames, JsonSpellings) {
  EXPECT_EQ(lens_kind_name(LensKind::kBrown), "brown");
  EXPECT_EQ(lens_kind_name(LensKind::kFisheye), "fisheye");
  EXPECT_EQ(lens_kind_name(LensKind::kRadial), "radial");
  EXPECT_EQ(map_direction_name(MapDirection::kUndistortedToDistorted), "undistorted_to_distorted");
  EXPECT_EQ(map_direction_name(MapDirection::kDistortedToUndistorted), "distorted_to_undistorted");
}

}  // namespace
}  // namespace ldc

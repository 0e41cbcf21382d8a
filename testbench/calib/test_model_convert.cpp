// SPDX-License-Identifier: Apache-2.0
// Tests of the radial backward <-> forward model conversion (calib/model_convert.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "calib/model_convert.h"
#include "host/lens/backward_map.h"
#include "host/util/error.h"

namespace ldc {
namespace {

/// A synthetic barrel in discorpy's backward form for a 640x480 image.
LensModel synthetic_backward() {
  LensModel lens;
  lens.kind = LensKind::kRadial;
  lens.direction = MapDirection::kUndistortedToDistorted;
  lens.image_width = 640;
  lens.image_height = 480;
  lens.xcenter = 325.5;
  lens.ycenter = 236.25;
  lens.radial = {1.0, -1.5e-5, -6e-7, 2e-10, 0.0};  // r_d / r_u = 0.91 at the corners
  return lens;
}

/// discorpy's published backward model of dot_pattern_01.jpg (docs/source/usage/demo_01.rst).
LensModel discorpy_dot_pattern_01() {
  LensModel lens;
  lens.kind = LensKind::kRadial;
  lens.direction = MapDirection::kUndistortedToDistorted;
  lens.image_width = 2560;
  lens.image_height = 2160;
  lens.xcenter = 1252.1528590042283;
  lens.ycenter = 1008.9088499595639;
  lens.radial = {1.00027631e+00, -1.25730878e-06, -1.43170401e-08, -1.65727563e-12, 7.89109870e-16};
  return lens;
}

/// Max / RMS difference of the two backward maps computed by compute_backward_map (independent
/// of convert_radial_direction's own radial table).
void dense_map_difference(const LensModel& a, const LensModel& b, double* max_err,
                          double* rms_err) {
  OutputGeometry g;
  g.width = a.image_width;
  g.height = a.image_height;
  g.camera = {1, 1, a.xcenter, a.ycenter};
  const DenseMap ma = compute_backward_map(a, g);
  const DenseMap mb = compute_backward_map(b, g);
  double mx = 0, sq = 0;
  for (std::size_t i = 0; i < ma.x.size(); ++i) {
    const double d = std::hypot(ma.x[i] - mb.x[i], ma.y[i] - mb.y[i]);
    mx = std::max(mx, d);
    sq += d * d;
  }
  *max_err = mx;
  *rms_err = std::sqrt(sq / static_cast<double>(ma.x.size()));
}

TEST(ModelConvert, BackwardToForwardAndBackAgain) {
  const LensModel original = synthetic_backward();
  const ConversionResult fwd = convert_radial_direction(original, 5);
  EXPECT_EQ(fwd.model.direction, MapDirection::kDistortedToUndistorted);
  EXPECT_EQ(fwd.model.kind, LensKind::kRadial);
  EXPECT_DOUBLE_EQ(fwd.model.xcenter, original.xcenter);
  EXPECT_EQ(fwd.model.radial.size(), 5u);
  const ConversionResult back = convert_radial_direction(fwd.model, 5);
  EXPECT_EQ(back.model.direction, MapDirection::kUndistortedToDistorted);
  double fwd_max = 0, fwd_rms = 0, back_max = 0, back_rms = 0, rt_max = 0, rt_rms = 0;
  dense_map_difference(original, fwd.model, &fwd_max, &fwd_rms);
  dense_map_difference(fwd.model, back.model, &back_max, &back_rms);
  dense_map_difference(original, back.model, &rt_max, &rt_rms);
  std::printf(
      "backward->forward (5 coef): reported max %.3g rms %.3g px, dense map max %.3g "
      "rms %.3g px; forward->backward: reported max %.3g px, dense %.3g px; round trip "
      "vs original: dense max %.3g rms %.3g px\n",
      fwd.max_map_error_px, fwd.rms_map_error_px, fwd_max, fwd_rms, back.max_map_error_px, back_max,
      rt_max, rt_rms);
  // The reported error (against the model converted from) is what the dense maps show.
  EXPECT_NEAR(fwd.max_map_error_px, fwd_max, 1e-4 + 0.01 * fwd_max);
  EXPECT_NEAR(fwd.rms_map_error_px, fwd_rms, 1e-4 + 0.01 * fwd_rms);
  EXPECT_NEAR(back.max_map_error_px, back_max, 1e-4 + 0.01 * back_max);
  EXPECT_LE(fwd.max_map_error_px, 0.02);
  EXPECT_LE(back.max_map_error_px, 0.02);
  // Round trip: at most the sum of the two legs.
  EXPECT_LE(rt_max, fwd.max_map_error_px + back.max_map_error_px);
  EXPECT_LE(rt_max, 0.02);
  EXPECT_EQ(back.model.provenance["conversion"]["num_coef"], 5);
  EXPECT_EQ(back.model.provenance["converted_from"]["direction"], "distorted_to_undistorted");
}

TEST(ModelConvert, MoreCoefficientsFitBetter) {
  const LensModel original = synthetic_backward();
  const double e2 = convert_radial_direction(original, 2).max_map_error_px;
  const double e4 = convert_radial_direction(original, 4).max_map_error_px;
  const double e7 = convert_radial_direction(original, 7).max_map_error_px;
  std::printf("max map error with 2 / 4 / 7 coefficients: %.3g / %.3g / %.3g px\n", e2, e4, e7);
  EXPECT_GT(e2, 0.5);  // a single cubic term cannot follow this lens
  EXPECT_LT(e4, e2);
  EXPECT_LT(e7, e4);
  EXPECT_LE(e7, 0.005);
}

TEST(ModelConvert, DiscorpyPublishedModel) {
  const LensModel original = discorpy_dot_pattern_01();
  const ConversionResult fwd = convert_radial_direction(original, 5);
  std::printf(
      "discorpy dot_pattern_01 backward->forward: max %.3g px, rms %.3g px over "
      "2560x2160\n",
      fwd.max_map_error_px, fwd.rms_map_error_px);
  EXPECT_LE(fwd.max_map_error_px, 0.01);
  EXPECT_LE(fwd.rms_map_error_px, fwd.max_map_error_px);
  // Near the centre the forward factor r_u / r_d is close to 1 / k0.
  EXPECT_NEAR(fwd.model.radial[0], 1.0 / original.radial[0], 2e-4);
  EXPECT_EQ(fwd.model.image_width, 2560);
}

TEST(ModelConvert, RejectsWhatCannotBeConverted) {
  LensModel brown;
  brown.kind = LensKind::kBrown;
  brown.image_width = 640;
  brown.image_height = 480;
  try {
    convert_radial_direction(brown, 5);
    FAIL() << "expected ldc::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kUsage);
    EXPECT_NE(std::string(e.what()).find("radial"), std::string::npos) << e.what();
  }
  EXPECT_THROW(convert_radial_direction(synthetic_backward(), 0), Error);
  EXPECT_THROW(convert_radial_direction(synthetic_backward(), 13), Error);
  LensModel no_size = synthetic_backward();
  no_size.image_width = 0;
  no_size.image_height = 0;
  EXPECT_THROW(convert_radial_direction(no_size, 5), Error);
  EXPECT_NO_THROW(convert_radial_direction(no_size, 5, 640, 480));
  // r_d = r_u (1 - 2e-6 r_u^2) peaks at r_u = 408 px (r_d = 272 px): the 707 px corners of the
  // source image have no undistorted radius.
  LensModel folding = synthetic_backward();
  folding.radial = {1.0, 0.0, -2e-6};
  folding.image_width = 1000;
  folding.image_height = 1000;
  folding.xcenter = 500;
  folding.ycenter = 500;
  try {
    convert_radial_direction(folding, 5);
    FAIL() << "expected ldc::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kModel) << e.what();
  }
}

}  // namespace
}  // namespace ldc

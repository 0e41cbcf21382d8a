// SPDX-License-Identifier: Apache-2.0
// Coefficient fitters (host/fit_poly, fit_radial, fit_mesh): exactness where the evaluator can
// represent the lens, the accuracy targets on half-size but equivalent barrel and fisheye
// cases, refusal with the achieved error, minimax refinement, fitted vs sampled meshes, tangential
// terms, the other lens models, and the memory target at full size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "host/fit/fit_mesh.h"
#include "host/fit/fit_poly.h"
#include "host/fit/fit_radial.h"
#include "host/hw/coord_modes.h"
#include "host/lens/backward_map.h"
#include "host/lens/lens_io.h"
#include "host/util/error.h"

namespace ldc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Scene {
  LensModel lens;
  OutputGeometry geo;
  DenseMap exact;
  int w = 0, h = 0;
};

Scene make_scene(const LensModel& lens, const GeometryOptions& go = {}) {
  Scene s;
  s.lens = lens;
  s.geo = make_output_geometry(lens, go);
  s.exact = compute_backward_map(lens, s.geo);
  s.w = lens.image_width;
  s.h = lens.image_height;
  return s;
}

/// The 1080p barrel of the issue at half size: same normalized geometry (f and centre halved).
Scene barrel_half() {
  LensModel l;
  l.kind = LensKind::kBrown;
  l.image_width = 960;
  l.image_height = 540;
  l.camera = CameraMatrix{500, 500, 479.5, 269.5};
  l.brown = {-0.3, 0.1, 0, 0, 0, 0, 0, 0};
  return make_scene(l);
}

/// The report's 1280x800 Kannala-Brandt fisheye (FOV > 150 deg) at half size, rectified to a
/// pinhole view.
Scene fisheye_half() {
  LensModel l;
  l.kind = LensKind::kFisheye;
  l.image_width = 640;
  l.image_height = 400;
  l.camera = CameraMatrix{240, 240, 319.5, 199.5};
  l.fisheye = {-0.013, 0.0011, -0.0017, 0.0003};
  GeometryOptions go;
  go.camera = CameraMatrix{160, 160, 319.5, 199.5};
  return make_scene(l, go);
}

GenFormat fmt(CoordMode m) {
  return default_gen_format(m, Preset::kDefault);
}

RadialFit poly_fit(const Scene& s, int degree, bool tangential, double bound = kInf,
                   int iterations = 40) {
  PolyFitOptions o;
  o.degree = degree;
  o.tangential = tangential;
  o.minimax_iterations = iterations;
  const PolyModel m =
      fit_poly_model(s.exact, evaluator_input_camera(s.lens), s.geo.camera, s.w, s.h, o);
  return quantize_poly(m, s.exact, fmt(CoordMode::kPoly), bound);
}

RadialFit radial_fit(const Scene& s, double bound = kInf) {
  const RadialModel m = fit_radial_model(s.exact, evaluator_input_camera(s.lens), s.geo.camera, s.w,
                                         s.h, RadialFitOptions{});
  return quantize_radial(m, s.exact, fmt(CoordMode::kRadial), bound);
}

MeshFit mesh_fit(const Scene& s, int log2, bool fitted, double bound = kInf) {
  MeshFitOptions o;
  o.log2_spacing = log2;
  o.fitted = fitted;
  const LensModel lens = s.lens;
  const CameraMatrix k = s.geo.camera;
  o.exact_at = [lens, k](double u, double v, double* x, double* y) {
    return distort_point(lens, (u - k.cx) / k.fx, (v - k.cy) / k.fy, x, y);
  };
  return quantize_mesh(fit_mesh_model(s.exact, s.w, s.h, o), s.exact, fmt(CoordMode::kMesh), bound);
}

/// The generator LUT's coordinate error, measured here rather than read from the fitter's report:
/// the largest Euclidean distance from the exact map over the pixels whose exact source can reach
/// the image (x in [-1, W), y in [-1, H)). Where one of the two positions is coded "outside" (or
/// lies beyond that range) and the other is inside it, the error is the inside one's distance to
/// the edge of the range: the nearest position that would give the same (border) output.
double measured_max_error(const Scene& s, const QuantizedLut& lut) {
  const double inv = std::ldexp(1.0, -lut.format.frac_bits);
  auto reach = [&](double x, double y) { return x >= -1 && x < s.w && y >= -1 && y < s.h; };
  auto edge = [&](double x, double y) { return std::min({x + 1, s.w - x, y + 1, s.h - y}); };
  double worst = 0;
  for (std::size_t i = 0; i < lut.size(); ++i) {
    if (!s.exact.valid(i)) continue;
    const bool out = lut.x[i] == lut.format.outside_raw;
    const double x = static_cast<double>(lut.x[i]) * inv, y = static_cast<double>(lut.y[i]) * inv;
    const double ex = s.exact.x[i], ey = s.exact.y[i];
    const bool exact_in = reach(ex, ey);
    if (exact_in && !out)
      worst = std::max(worst, std::hypot(x - ex, y - ey));
    else if (exact_in)
      worst = std::max(worst, edge(ex, ey));
    else if (!out && reach(x, y))
      worst = std::max(worst, edge(x, y));
  }
  return worst;
}

/// The target check on an independent measurement, and the fitter's own figure must agree with it.
template <class Fit>
double checked_error(const Scene& s, const Fit& f) {
  const double m = measured_max_error(s, f.lut);
  EXPECT_NEAR(f.report.quantized.stats.max, m, 1e-9) << "the fitter's self-reported error";
  return m;
}

TEST(FitPoly, BrownWithinTheEvaluatorIsExactBeforeQuantization) {
  const Scene s = barrel_half();
  const RadialFit f = poly_fit(s, 2, false);
  EXPECT_LT(f.report.fit_max, 1e-6);  // k1, k2 of a Brown lens are a degree-2 P(s)
  EXPECT_LT(checked_error(s, f), 1.0 / 1024);
  EXPECT_EQ(f.report.quantized.outside_mismatch, 0u);
  EXPECT_EQ(f.report.quantized.stats.count, 960u * 540u);
  // The report is the hardware-equivalent error of the LUT it returns.
  EXPECT_DOUBLE_EQ(generator_coord_error(s.exact, f.lut, s.w, s.h).stats.max,
                   f.report.quantized.stats.max);
}

TEST(FitTargets, BarrelPolyRadialAndMesh) {
  const Scene s = barrel_half();
  // 1080p targets: poly and radial <= 1/64 px; mesh at the equivalent spacing (8 px at half size
  // = 16 px at 1080p) <= 1/16 px, halved with the frame: <= 1/32 px.
  // The errors are measured here (measured_max_error), not taken from the fitters' reports.
  EXPECT_LE(checked_error(s, poly_fit(s, 4, true, 1.0 / 64)), 1.0 / 64);
  EXPECT_LE(checked_error(s, radial_fit(s, 1.0 / 64)), 1.0 / 64);
  const MeshFit fitted = mesh_fit(s, 3, true, 1.0 / 32);
  const MeshFit sampled = mesh_fit(s, 3, false);
  EXPECT_LE(checked_error(s, fitted), 1.0 / 32);
  // Fitting the nodes beats sampling them on a curved map (before the Q12.6 rounding, which is
  // of the same size here and hides part of the gain after it).
  EXPECT_LT(fitted.report.fit_max, 0.7 * sampled.report.fit_max);
  EXPECT_LT(fitted.report.quantized.stats.mean, sampled.report.quantized.stats.mean);
}

TEST(FitTargets, MeshMemoryAtFullSize) {
  // 1080p, 16 px spacing: 121 x 69 nodes of 36 bits plus one register, <= 1/200 of the full LUT.
  const ModeCost c = generator_cost(CoordMode::kMesh, fmt(CoordMode::kMesh), 1920, 1080, 4);
  EXPECT_EQ(c.map_bits, 121 * 69 * 36 + 32);
  EXPECT_LE(c.map_bits * 200, 1920LL * 1080 * 46);
}

TEST(FitTargets, FisheyeRadialAndMeshMeetOneEighthPolyRefuses) {
  const Scene s = fisheye_half();
  // Targets 1/8 px at full size, halved with the frame: 1/16 px.
  const double bound = 1.0 / 16;
  EXPECT_LE(checked_error(s, radial_fit(s, bound)), bound);
  EXPECT_LE(checked_error(s, mesh_fit(s, 3, true, bound)), bound);
  try {
    poly_fit(s, 4, true, bound);
    ADD_FAILURE() << "a degree-4 polynomial in r^2 should not follow this fisheye to 1/16 px";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kBound);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cannot meet the coordinate error bound 0.0625 px"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("max error against the exact map is"), std::string::npos) << msg;
  }
}

TEST(FitPoly, MinimaxRefinementLowersTheWorstCase) {
  const Scene s = fisheye_half();
  const double ls = poly_fit(s, 4, true, kInf, 0).report.fit_max;
  const double mm = poly_fit(s, 4, true, kInf, 40).report.fit_max;
  EXPECT_LT(mm, 0.8 * ls) << "least squares " << ls << " px, minimax " << mm << " px";
}

TEST(FitPoly, RealLensNeedsItsTangentialTerms) {
  const Scene s =
      make_scene(load_lens(std::string(LDC_SOURCE_DIR) + "/vectors/demo/left_intrinsics.yml"));
  const RadialFit with = poly_fit(s, 3, true);
  const RadialFit without = poly_fit(s, 3, false);
  EXPECT_LE(checked_error(s, with), 1.0 / 64);
  EXPECT_GT(without.report.quantized.stats.max, 0.1);  // p1 = 0.00178 moves pixels by ~1 px
}

TEST(FitPoly, RationalAndDiscorpyModelsAreApproximated) {
  LensModel rational;
  rational.kind = LensKind::kBrown;
  rational.rational = true;
  rational.image_width = 160;
  rational.image_height = 120;
  rational.camera = CameraMatrix{130, 130, 79.5, 59.5};
  rational.brown = {-0.2, 0.05, 0, 0, 0, 0.1, 0.01, 0};
  const Scene rs = make_scene(rational);
  EXPECT_LE(checked_error(rs, poly_fit(rs, 4, true)), 1.0 / 64);
  LensModel radial;
  radial.kind = LensKind::kRadial;
  radial.image_width = 160;
  radial.image_height = 120;
  radial.xcenter = 81.3;
  radial.ycenter = 58.6;
  radial.radial = {1.0, -6.0e-4, -8.0e-6, 0.0, 0.0};  // discorpy: odd powers of r too
  const Scene s = make_scene(radial);
  EXPECT_LE(checked_error(s, poly_fit(s, 4, false)), 1.0 / 16);
  EXPECT_LE(checked_error(s, radial_fit(s)), 1.0 / 64);
}

TEST(FitMesh, EverySpacingOfTheHardwareIsFittedAndBeatsSampling) {
  // 320x240 with the 1080p barrel's normalized geometry; m = 2..7 (4..128 px cells).
  LensModel l;
  l.kind = LensKind::kBrown;
  l.image_width = 320;
  l.image_height = 240;
  l.camera = CameraMatrix{166.5, 166.5, 159.5, 119.5};
  l.brown = {-0.3, 0.1, 0, 0, 0, 0, 0, 0};
  const Scene s = make_scene(l);
  double previous = 0;
  for (int m = hw::kMeshMinLog2; m <= hw::kMeshMaxLog2; ++m) {
    const MeshFit fitted = mesh_fit(s, m, true);
    const MeshFit sampled = mesh_fit(s, m, false);
    EXPECT_EQ(fitted.params.log2_spacing, m);
    EXPECT_EQ(fitted.params.cols, ((320 - 1) >> m) + 2) << "m = " << m;
    EXPECT_EQ(fitted.params.rows, ((240 - 1) >> m) + 2) << "m = " << m;
    EXPECT_LT(fitted.report.fit_max, sampled.report.fit_max) << "m = " << m;
    EXPECT_GT(fitted.report.fit_max, previous) << "m = " << m << ": coarser mesh, larger error";
    previous = fitted.report.fit_max;
    // The report is the hardware-equivalent error of the generator's LUT.
    EXPECT_DOUBLE_EQ(generator_coord_error(s.exact, fitted.lut, s.w, s.h).stats.max,
                     fitted.report.quantized.stats.max)
        << "m = " << m;
  }
}

TEST(FitMesh, RejectsSpacingOutsideTheHardware) {
  const Scene s = barrel_half();
  MeshFitOptions o;
  o.log2_spacing = 8;
  EXPECT_THROW(fit_mesh_model(s.exact, s.w, s.h, o), Error);
}

}  // namespace
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Tests of the line-grid calibrator (Cho's model): extraction, initial guess, both objectives,
// maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "calib/lines_calibrator.h"
#include "calib/lines_extract.h"
#include "calib/target_renderer.h"
#include "host/lens/backward_map.h"
#include "host/lens/lens_io.h"
#include "host/util/error.h"
#include "testbench/shared_data.h"

namespace ldc {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

/// RMS and max distance between the exact backward maps of two lenses over their frames.
void map_difference(const LensModel& a, const LensModel& b, double* rms, double* worst) {
  const DenseMap ma = compute_backward_map(a, make_output_geometry(a, {}));
  const DenseMap mb = compute_backward_map(b, make_output_geometry(b, {}));
  double sq = 0;
  *worst = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ma.x.size(); ++i) {
    if (!ma.valid(i) || !mb.valid(i)) continue;
    const double d = std::hypot(ma.x[i] - mb.x[i], ma.y[i] - mb.y[i]);
    sq += d * d;
    *worst = std::max(*worst, d);
    ++n;
  }
  ASSERT_GT(n, 0u);
  *rms = std::sqrt(sq / static_cast<double>(n));
}

/// Largest difference of the corrected radius of two models with the same centre over
/// distorted radii 0..r_max (px): how far apart the two corrections put a point.
double correction_difference(const ChoModel& a, const ChoModel& b, double r_max) {
  double worst = 0;
  for (int i = 0; i <= 400; ++i) {
    const double rd = r_max * i / 400.0;
    double ua = 0, ub = 0;
    if (!cho_undistort_radius(a, rd, &ua) || !cho_undistort_radius(b, rd, &ub)) return INFINITY;
    worst = std::max(worst, std::abs(ua - ub));
  }
  return worst;
}

TargetSpec line_grid(const ChoModel& truth) {
  TargetSpec spec;
  spec.kind = TargetSpec::kLines;
  spec.cols = 17;
  spec.rows = 13;
  spec.pitch_px = 44;
  spec.feature_px = 3;
  spec.origin_x = truth.center.x;
  spec.origin_y = truth.center.y;
  return spec;
}

ChoModel barrel() {
  ChoModel m;
  m.center = {331.5, 236.25};
  m.k1 = -6.4e-7;
  m.k2 = 3e-13;
  return m;
}

TEST(LinesModel, DistortRadiusMatchesChoFormula) {
  ChoModel m;
  m.k1 = -8e-7;
  m.k2 = 3e-13;
  // 300 * (1 - 8e-7 * 9e4 + 3e-13 * 8.1e9) = 300 * 0.93043
  EXPECT_NEAR(cho_distort_radius(m, 300.0), 279.129, 1e-9);
  double ru = 0;
  ASSERT_TRUE(cho_undistort_radius(m, 279.129, &ru));
  EXPECT_NEAR(ru, 300.0, 1e-9);
  ASSERT_TRUE(cho_undistort_radius(m, 0.0, &ru));
  EXPECT_EQ(ru, 0.0);
  // Monotonic everywhere (9 k1^2 < 20 k2): the image corner of a 640x480 frame, r_d = 400 px,
  // comes from r_u = 481.5788 px (bisection by hand).
  ASSERT_TRUE(cho_undistort_radius(m, 400.0, &ru));
  EXPECT_NEAR(ru, 481.5788481, 1e-6);
}

TEST(LinesModel, LensIsRadialUndistortedToDistortedWithTheSameMap) {
  ChoModel m = barrel();
  const LensModel lens = cho_to_lens(m, kWidth, kHeight);
  EXPECT_EQ(lens.kind, LensKind::kRadial);
  EXPECT_EQ(lens.direction, MapDirection::kUndistortedToDistorted);
  ASSERT_EQ(lens.radial.size(), 5u);
  EXPECT_EQ(lens.radial[0], 1.0);
  EXPECT_EQ(lens.radial[1], 0.0);
  EXPECT_EQ(lens.radial[2], -6.4e-7);
  EXPECT_EQ(lens.radial[3], 0.0);
  EXPECT_EQ(lens.radial[4], 3e-13);
  // Undistorted (100, -50) px from the centre: r^2 = 12500, factor 1 - 0.008 + 4.6875e-5.
  double sx = 0, sy = 0;
  ASSERT_TRUE(distort_point(lens, 100.0, -50.0, &sx, &sy));
  EXPECT_NEAR(sx, 331.5 + 100.0 * 0.992046875, 1e-9);
  EXPECT_NEAR(sy, 236.25 - 50.0 * 0.992046875, 1e-9);
  const cv::Point2d d = cho_distort(m, {431.5, 186.25});
  EXPECT_NEAR(d.x, sx, 1e-9);
  EXPECT_NEAR(d.y, sy, 1e-9);
  cv::Point2d u;
  ASSERT_TRUE(cho_undistort(m, d, &u));
  EXPECT_NEAR(u.x, 431.5, 1e-9);
  EXPECT_NEAR(u.y, 186.25, 1e-9);
}

/// Cho's synthetic experiment: an analytic template of straight, parallel, perpendicular lines
/// (pitch 40 px) about the centre of a 640x480 image, seen through r_d = r_u (1 + k1 r_u^2 +
/// k2 r_u^4). Every crossing inside the frame is a base point with positions +-10 px along
/// both lines; the same points feed both objectives (the straight-line objective gets every
/// point of a line, the parallel/perpendicular one the chords).
struct ChapterData {
  GroupedLines lines;
  std::vector<BasePoint> base_points;
};

ChapterData chapter_points(const ChoModel& truth, double noise, std::mt19937_64* rng) {
  constexpr double kPitch = 40, kOffset = 10;
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto observe = [&](double xu, double yu) {
    cv::Point2d p = cho_distort(truth, truth.center + cv::Point2d(xu, yu));
    if (noise > 0) {
      p.x += noise * gauss(*rng);
      p.y += noise * gauss(*rng);
    }
    return p;
  };
  auto inside = [&](double xu, double yu) {
    const cv::Point2d p = cho_distort(truth, truth.center + cv::Point2d(xu, yu));
    return p.x >= 0 && p.x <= kWidth - 1 && p.y >= 0 && p.y <= kHeight - 1;
  };
  ChapterData d;
  constexpr int kHalf = 12;  // undistorted crossings up to 480 px from the centre
  std::vector<GridLine> rows(2 * kHalf + 1), cols(2 * kHalf + 1);
  for (int j = -kHalf; j <= kHalf; ++j) {
    for (int i = -kHalf; i <= kHalf; ++i) {
      const double xu = i * kPitch, yu = j * kPitch;
      if (!inside(xu - kOffset, yu) || !inside(xu + kOffset, yu) || !inside(xu, yu - kOffset) ||
          !inside(xu, yu + kOffset))
        continue;
      BasePoint b;
      b.row = j;
      b.col = i;
      b.base = observe(xu, yu);
      b.left = observe(xu - kOffset, yu);
      b.right = observe(xu + kOffset, yu);
      b.up = observe(xu, yu - kOffset);
      b.down = observe(xu, yu + kOffset);
      d.base_points.push_back(b);
      GridLine& row = rows[static_cast<std::size_t>(j + kHalf)];
      GridLine& col = cols[static_cast<std::size_t>(i + kHalf)];
      row.index = j;
      col.index = i;
      row.points.insert(row.points.end(), {b.left, b.base, b.right});
      col.points.insert(col.points.end(), {b.up, b.base, b.down});
    }
  }
  for (auto& l : rows) {
    if (l.points.size() >= 6) d.lines.horizontal.push_back(l);
  }
  for (auto& l : cols) {
    if (l.points.size() >= 6) d.lines.vertical.push_back(l);
  }
  d.lines.pitch = kPitch;
  return d;
}

struct TrialErrors {
  double k1 = 0, k2 = 0, px = 0;  // RMS over trials
};

/// Noisy trials per k1: 5 keeps the binary fast; LDC_CHAPTER_TRIALS=N runs more
/// (docs/calib-lines.md quotes 20).
int chapter_trials() {
  const char* env = std::getenv("LDC_CHAPTER_TRIALS");
  const int n = env ? std::atoi(env) : 0;
  return n > 0 ? n : 5;
}

TEST(LinesCalibrator, ChapterSyntheticExperimentBothObjectives) {
  const std::uint64_t seed = 20240611;
  std::mt19937_64 rng(seed);
  std::printf(
      "Cho's synthetic experiment: 640x480, centre known (319.5, 239.5), k2 = 3e-13, pitch 40 px,\n"
      "base-point offset 10 px, noise sigma per coordinate; seed %llu; errors are RMS over "
      "trials;\n"
      "px = largest difference of the corrected radius over r_d <= 400 px\n",
      static_cast<unsigned long long>(seed));
  std::printf("%9s %5s %6s | %10s %10s %7s | %10s %10s %7s | %10s %7s\n", "k1", "noise", "trials",
              "straight dk1", "dk2", "px", "parallel dk1", "dk2", "px", "guess dk1", "px");
  const double r_max = std::hypot(319.5, 239.5);
  for (double noise : {0.0, 0.2}) {
    const int trials = noise > 0 ? chapter_trials() : 1;
    for (int step = 0; step <= 4; ++step) {
      ChoModel truth;
      truth.center = {319.5, 239.5};
      truth.k1 = -8e-7 + step * 0.8e-7;
      truth.k2 = 3e-13;
      TrialErrors e[3];
      for (int t = 0; t < trials; ++t) {
        const ChapterData d = chapter_points(truth, noise, &rng);
        ASSERT_GE(d.lines.horizontal.size(), 9u);
        ASSERT_GE(d.lines.vertical.size(), 13u);
        const SlopeGuess guess = initial_guess_from_slopes(d.lines, truth.center, r_max);
        LinesFitOptions o;
        o.fit_center = false;
        ChoModel fitted[3];
        o.objective = LinesObjective::kStraightness;
        fitted[0] = fit_cho_model(d.lines, d.base_points, guess.model, 400.0, o).model;
        o.objective = LinesObjective::kParallelPerpendicular;
        fitted[1] = fit_cho_model(d.lines, d.base_points, guess.model, 400.0, o).model;
        fitted[2] = guess.model;
        for (int k = 0; k < 3; ++k) {
          const double dk1 = fitted[k].k1 - truth.k1, dk2 = fitted[k].k2 - truth.k2;
          const double px = correction_difference(fitted[k], truth, r_max);
          e[k].k1 += dk1 * dk1 / trials;
          e[k].k2 += dk2 * dk2 / trials;
          e[k].px += px * px / trials;
        }
      }
      for (auto& x : e) {
        x.k1 = std::sqrt(x.k1);
        x.k2 = std::sqrt(x.k2);
        x.px = std::sqrt(x.px);
      }
      std::printf("%9.2e %5.1f %6d | %10.2e %10.2e %7.4f | %10.2e %10.2e %7.4f | %10.2e %7.3f\n",
                  truth.k1, noise, trials, e[0].k1, e[0].k2, e[0].px, e[1].k1, e[1].k2, e[1].px,
                  e[2].k1, e[2].px);
      if (noise == 0) {
        EXPECT_LT(e[0].px, 0.002) << "straight, k1 " << truth.k1;
        EXPECT_LT(e[1].px, 0.002) << "parallel, k1 " << truth.k1;
        EXPECT_LT(e[0].k1, 1e-3 * std::abs(truth.k1));
        EXPECT_LT(e[1].k1, 1e-3 * std::abs(truth.k1));
      } else {
        // The straight-line objective uses whole lines, the parallel/perpendicular one 20 px
        // chords: with 0.2 px noise its angles are ~7x noisier (docs/calib-lines.md).
        EXPECT_LT(e[0].px, 0.5) << "straight, k1 " << truth.k1;
        EXPECT_LT(e[0].k1, 0.02 * std::abs(truth.k1)) << "straight, k1 " << truth.k1;
        EXPECT_LT(e[1].px, 3.0) << "parallel, k1 " << truth.k1;
        EXPECT_LT(e[1].k1, 0.15 * std::abs(truth.k1)) << "parallel, k1 " << truth.k1;
      }
      EXPECT_LT(e[2].k1, 0.05 * std::abs(truth.k1)) << "initial guess, k1 " << truth.k1;
      EXPECT_LT(e[2].px, 1.5) << "initial guess, k1 " << truth.k1;
    }
  }
}

TEST(LinesExtract, SubPixelPointsOfRenderedGrid) {
  const ChoModel truth = barrel();
  const LensModel lens = cho_to_lens(truth, kWidth, kHeight);
  const TargetSpec spec = line_grid(truth);
  const cv::Mat img = render_target(spec, lens, kWidth, kHeight, RenderOptions{});
  const LineExtraction ex = extract_lines(img);
  std::printf("%s\n", ex.describe().c_str());
  EXPECT_EQ(ex.polarity, LinePolarity::kDark);
  EXPECT_NEAR(ex.width, 3.0, 0.3);
  EXPECT_GE(ex.lines.horizontal.size(), 11u);
  EXPECT_GE(ex.lines.vertical.size(), 15u);
  // Every point, corrected with the true model, must lie on its ideal line (a multiple of the
  // pitch from the target centre).
  for (int fam = 0; fam < 2; ++fam) {
    const auto& lines = fam == 0 ? ex.lines.horizontal : ex.lines.vertical;
    double sq = 0, worst = 0;
    int n = 0;
    for (const auto& l : lines) {
      std::vector<double> across;
      double mean = 0;
      for (const auto& q : l.points) {
        cv::Point2d u;
        ASSERT_TRUE(cho_undistort(truth, q, &u));
        across.push_back(fam == 0 ? u.y - spec.origin_y : u.x - spec.origin_x);
        mean += across.back() / static_cast<double>(l.points.size());
      }
      const double ideal = std::round(mean / spec.pitch_px) * spec.pitch_px;
      for (double a : across) {
        sq += (a - ideal) * (a - ideal);
        worst = std::max(worst, std::abs(a - ideal));
        ++n;
      }
    }
    const double rms = std::sqrt(sq / n);
    std::printf("%s lines: %d points, error rms %.4f max %.4f px\n",
                fam == 0 ? "horizontal" : "vertical", n, rms, worst);
    EXPECT_LT(rms, 0.02);
    EXPECT_LT(worst, 0.08);
  }
}

ChoModel pincushion() {
  ChoModel m;
  m.center = {306.0, 251.5};
  m.k1 = 4e-7;
  m.k2 = -1e-13;
  return m;
}

TEST(LinesCalibrator, RecoversMapFromRenderedGrid) {
  struct Case {
    const char* name;
    ChoModel truth;
    double noise, blur;
    unsigned seed;
  };
  for (const Case& c : {Case{"barrel, clean", barrel(), 0.0, 0.0, 11},
                        Case{"barrel, noise 2 + blur 0.7", barrel(), 2.0, 0.7, 11},
                        Case{"pincushion, noise 2 + blur 0.7", pincushion(), 2.0, 0.7, 12}}) {
    const LensModel lens = cho_to_lens(c.truth, kWidth, kHeight);
    RenderOptions ro;
    ro.noise_sigma = c.noise;
    ro.blur_sigma = c.blur;
    ro.seed = c.seed;
    const cv::Mat img = render_target(line_grid(c.truth), lens, kWidth, kHeight, ro);
    const LinesCalibration cal = calibrate_lines(img, {}, c.name);
    double rms = 0, worst = 0;
    map_difference(lens, cal.lens, &rms, &worst);
    std::printf(
        "%s (noise seed %llu): centre (%.3f, %.3f) k1 %.5g k2 %.5g; residual after rms %.4f / %.4f "
        "px; "
        "map vs truth rms %.4f max %.4f px\n",
        c.name, static_cast<unsigned long long>(ro.seed), cal.model.center.x, cal.model.center.y,
        cal.model.k1, cal.model.k2, cal.after.horizontal.all.rms, cal.after.vertical.all.rms, rms,
        worst);
    EXPECT_LE(rms, 0.05) << c.name;
    EXPECT_LE(worst, 0.15) << c.name;
    EXPECT_LT(cal.after.horizontal.all.rms, 0.05) << c.name;
    EXPECT_GT(cal.before.horizontal.all.max, 4.0) << c.name;  // a visible distortion
  }
}

TEST(LinesCalibrator, ParallelPerpendicularObjectiveOnRenderedGrid) {
  const ChoModel truth = barrel();
  const LensModel lens = cho_to_lens(truth, kWidth, kHeight);
  const cv::Mat img = render_target(line_grid(truth), lens, kWidth, kHeight, RenderOptions{});
  LinesCalibrationOptions o;
  o.fit.objective = LinesObjective::kParallelPerpendicular;
  const LinesCalibration cal = calibrate_lines(img, o, "rendered");
  double rms = 0, worst = 0;
  map_difference(lens, cal.lens, &rms, &worst);
  std::printf(
      "parallel/perpendicular: %zu base points, centre (%.3f, %.3f) k1 %.5g k2 %.5g, E %.3g; map "
      "vs truth "
      "rms %.4f max %.4f px\n",
      cal.base_points.size(), cal.model.center.x, cal.model.center.y, cal.model.k1, cal.model.k2,
      cal.parallel.e, rms, worst);
  EXPECT_GE(cal.base_points.size(), 100u);
  EXPECT_LE(rms, 0.05);
  EXPECT_LE(worst, 0.15);
}

TEST(LinesCalibrator, BinaryImageOfThinLines) {
  // The rendered grid thresholded to 0 / 255: the centres are quantized to the pixel grid, the
  // smoothing along the lines and the many points average most of it out.
  const ChoModel truth = barrel();
  const LensModel lens = cho_to_lens(truth, kWidth, kHeight);
  const cv::Mat grey = render_target(line_grid(truth), lens, kWidth, kHeight, RenderOptions{});
  const cv::Mat binary = grey > 128;
  const LinesCalibration cal = calibrate_lines(binary, {}, "binary");
  double rms = 0, worst = 0;
  map_difference(lens, cal.lens, &rms, &worst);
  std::printf(
      "binary: %zu + %zu lines, residual after rms %.4f / %.4f px; map vs truth rms %.4f max %.4f "
      "px\n",
      cal.lines.horizontal.size(), cal.lines.vertical.size(), cal.after.horizontal.all.rms,
      cal.after.vertical.all.rms, rms, worst);
  EXPECT_LE(rms, 0.1);
  EXPECT_LE(worst, 0.3);
}

std::string real_image() {
  return LDC_SOURCE_DIR "/../shared/data/discorpy/line_pattern_01.jpg";
}

TEST(LinesCalibrator, DiscorpyLinePattern01Residuals) {
  LDC_REQUIRE_SHARED_FILE(real_image());
  const LinesCalibration c = calibrate_lines_file(real_image());
  std::printf("%s\n", c.extraction.describe().c_str());
  std::printf("centre (%.2f, %.2f) from %s (%.2f, %.2f); k1 %.6g k2 %.6g\n", c.model.center.x,
              c.model.center.y, c.start_center_source.c_str(), c.start_center.x, c.start_center.y,
              c.model.k1, c.model.k2);
  const Residuals& b = c.before;
  const Residuals& a = c.after;
  std::printf("before: horizontal max %.3f | vertical max %.3f px (discorpy ~2.55 / ~2.15)\n",
              b.horizontal.all.max, b.vertical.all.max);
  std::printf(
      "after: horizontal max %.3f mean %.4f rms %.4f | vertical max %.3f mean %.4f rms %.4f px\n"
      "       (discorpy published ~0.18 / ~0.106 max; re-run 0.156 / 0.126 max, 0.016 / 0.018 "
      "mean, "
      "0.023 / 0.026 rms)\n",
      a.horizontal.all.max, a.horizontal.all.mean, a.horizontal.all.rms, a.vertical.all.max,
      a.vertical.all.mean, a.vertical.all.rms);
  EXPECT_EQ(c.extraction.polarity, LinePolarity::kDark);
  EXPECT_GE(c.lines.horizontal.size(), 33u);
  EXPECT_GE(c.lines.vertical.size(), 39u);
  EXPECT_NEAR(c.lines.pitch, 62.3, 1.0);
  EXPECT_GT(b.horizontal.all.max, 2.0);
  EXPECT_GT(b.vertical.all.max, 1.8);
  // External reference: discorpy 1.7.0 re-run on the same image (../shared/data/discorpy/README.md,
  // demo_04: max 0.156 / 0.126, mean 0.016 / 0.018, rms 0.023 / 0.026 px, hor / ver). Ours is at
  // most 1.4x those on every statistic, and better than discorpy's vertical rms. Its maxima do not
  // reach discorpy's (docs/calib-lines.md, "Not reached").
  const double discorpy[2][3] = {{0.156, 0.016, 0.023}, {0.126, 0.018, 0.026}};
  const ResidualStats* fam[2] = {&a.horizontal.all, &a.vertical.all};
  for (int f = 0; f < 2; ++f) {
    EXPECT_LE(fam[f]->max, 1.4 * discorpy[f][0]) << (f ? "vertical" : "horizontal") << " max";
    EXPECT_LE(fam[f]->mean, 1.4 * discorpy[f][1]) << (f ? "vertical" : "horizontal") << " mean";
    EXPECT_LE(fam[f]->rms, 1.4 * discorpy[f][2]) << (f ? "vertical" : "horizontal") << " rms";
  }
  EXPECT_LT(a.vertical.all.rms, discorpy[1][2]);
  // Regression only: the measured 0.204 / 0.144 max, 0.0220 / 0.0187 mean, 0.0285 / 0.0241 rms
  // (docs/calib-lines.md) plus about 12 %.
  EXPECT_LT(a.horizontal.all.max, 0.23);
  EXPECT_LT(a.vertical.all.max, 0.17);
  EXPECT_LT(a.horizontal.all.mean, 0.025);
  EXPECT_LT(a.vertical.all.mean, 0.021);
  EXPECT_LT(a.horizontal.all.rms, 0.032);
  EXPECT_LT(a.vertical.all.rms, 0.027);
  // Pincushion of a few px: k1 > 0 (discorpy's backward model is also pincushion here).
  EXPECT_GT(c.model.k1, 0.0);
  EXPECT_TRUE(c.monotonic.ok);

  // The lens file round-trips with its provenance.
  const std::string path = LDC_BINARY_DIR "/test_lines_calibrator_lens.json";
  save_lens_json(c.lens, path);
  const LensModel back = load_lens(path);
  EXPECT_EQ(back.kind, LensKind::kRadial);
  EXPECT_EQ(back.direction, MapDirection::kUndistortedToDistorted);
  EXPECT_DOUBLE_EQ(back.radial[2], c.model.k1);
  EXPECT_DOUBLE_EQ(back.xcenter, c.model.center.x);
  EXPECT_EQ(back.provenance.at("calibrator"), "ldc calibrate lines");
  EXPECT_NEAR(
      back.provenance.at("residuals_px").at("after").at("horizontal").at("max").get<double>(),
      a.horizontal.all.max, 1e-12);
  std::filesystem::remove(path);
}

TEST(LinesCalibrator, BlankImageIsAnInputError) {
  const cv::Mat blank(kHeight, kWidth, CV_8UC1, cv::Scalar(128));
  try {
    calibrate_lines(blank, {}, "blank.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kInput);
    EXPECT_NE(std::string(e.what()).find("blank.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no contrast"), std::string::npos) << e.what();
  }
  cv::Mat noise(kHeight, kWidth, CV_8UC1);
  cv::randu(noise, cv::Scalar(100), cv::Scalar(156));
  EXPECT_THROW(calibrate_lines(noise, {}, "noise.png"), Error);
}

TEST(LinesCalibrator, TooFewLinesOfOneFamilySaysHowManyAndWhere) {
  const ChoModel truth = barrel();
  TargetSpec spec = line_grid(truth);
  spec.cols = 2;  // two vertical lines
  const cv::Mat img =
      render_target(spec, cho_to_lens(truth, kWidth, kHeight), kWidth, kHeight, RenderOptions{});
  try {
    calibrate_lines(img, {}, "two_columns.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.code(), Error::kInput) << msg;
    EXPECT_NE(msg.find("two_columns.png"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2 vertical lines"), std::string::npos) << msg;
    EXPECT_NE(msg.find("points at x = "), std::string::npos) << msg;
    EXPECT_NE(msg.find("need at least 3"), std::string::npos) << msg;
  }
}

TEST(LinesCalibrator, RefusesCentreOutsideAndFoldingModels) {
  ChoModel outside;
  outside.center = {-40.0, 200.0};
  outside.k1 = 1e-7;
  try {
    check_cho_model(outside, kWidth, kHeight, "case");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kModel);
    EXPECT_NE(std::string(e.what()).find("outside the 640x480 image"), std::string::npos)
        << e.what();
  }
  // 1 + 3 k1 r^2 = 0 at r = 1 / sqrt(9e-6) = 333.3 px (distorted 222.2 px) < the corner, 400 px.
  ChoModel folding;
  folding.center = {319.5, 239.5};
  folding.k1 = -3e-6;
  try {
    check_cho_model(folding, kWidth, kHeight, "case");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.code(), Error::kModel);
    EXPECT_NE(msg.find("not monotonic"), std::string::npos) << msg;
    EXPECT_NE(msg.find("undistorted radius 333."), std::string::npos) << msg;
    EXPECT_NE(msg.find("distorted radius 222."), std::string::npos) << msg;
  }
  const MonotonicCheck ok = check_cho_model(barrel(), kWidth, kHeight, "case");
  EXPECT_TRUE(ok.ok);
}

TEST(LinesCalibrator, ObjectivesAreZeroForTheTrueModelOfExactPoints) {
  std::mt19937_64 rng(1);
  ChoModel truth;
  truth.center = {319.5, 239.5};
  truth.k1 = -6.4e-7;
  truth.k2 = 3e-13;
  const ChapterData d = chapter_points(truth, 0.0, &rng);
  EXPECT_LT(straightness_objective(d.lines, truth), 1e-18);
  const ParallelPerpendicular p = parallel_perpendicular_objective(d.base_points, truth);
  EXPECT_LT(p.e, 1e-20);
  EXPECT_EQ(p.invalid, 0);
  ChoModel none = truth;
  none.k1 = none.k2 = 0;
  EXPECT_GT(straightness_objective(d.lines, none), 1e-2);
  EXPECT_GT(parallel_perpendicular_objective(d.base_points, none).e, 1e-6);
}

}  // namespace
}  // namespace ldc

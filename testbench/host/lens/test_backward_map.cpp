// SPDX-License-Identifier: Apache-2.0
// Tests of the output geometry, the exact backward map (against OpenCV) and external map files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "host/lens/backward_map.h"
#include "host/lens/external_map.h"
#include "host/lens/lens_io.h"
#include "host/util/error.h"

namespace ldc {
namespace {

namespace fs = std::filesystem;

LensModel brown(int w, int h, CameraMatrix k, std::array<double, 8> d) {
  LensModel m;
  m.kind = LensKind::kBrown;
  m.image_width = w;
  m.image_height = h;
  m.camera = k;
  m.brown = d;
  m.rational = d[5] != 0 || d[6] != 0 || d[7] != 0;
  return m;
}

LensModel fisheye(int w, int h, CameraMatrix k, std::array<double, 4> d) {
  LensModel m;
  m.kind = LensKind::kFisheye;
  m.image_width = w;
  m.image_height = h;
  m.camera = k;
  m.fisheye = d;
  return m;
}

LensModel radial(int w, int h, double xc, double yc, std::vector<double> k,
                 MapDirection dir = MapDirection::kUndistortedToDistorted) {
  LensModel m;
  m.kind = LensKind::kRadial;
  m.direction = dir;
  m.image_width = w;
  m.image_height = h;
  m.xcenter = xc;
  m.ycenter = yc;
  m.radial = std::move(k);
  return m;
}

LensModel left_intrinsics() {
  return load_lens(LDC_SOURCE_DIR "/testbench/data/left_intrinsics.yml");
}

cv::Mat camera_mat(const CameraMatrix& k) {
  return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
}

// Compares every pixel of `ours` with OpenCV's CV_32FC1 maps; prints the first mismatches.
void expect_maps_match(const DenseMap& ours, const cv::Mat& mx, const cv::Mat& my, double tol,
                       const std::string& what) {
  ASSERT_EQ(ours.width, mx.cols) << what;
  ASSERT_EQ(ours.height, mx.rows) << what;
  double worst = 0;
  int reported = 0;
  for (int v = 0; v < ours.height; ++v) {
    for (int u = 0; u < ours.width; ++u) {
      const std::size_t i = ours.index(u, v);
      const double ex = mx.at<float>(v, u), ey = my.at<float>(v, u);
      const double e = std::max(std::fabs(ours.x[i] - ex), std::fabs(ours.y[i] - ey));
      if (!(e <= tol) && reported < 5) {
        ADD_FAILURE() << what << ": pixel (" << u << ", " << v << ") ours (" << ours.x[i] << ", "
                      << ours.y[i] << ") OpenCV (" << ex << ", " << ey << ")";
        ++reported;
      }
      if (!(e <= worst)) worst = e;
    }
  }
  std::printf("%-40s max |ours - OpenCV| = %.3g px over %dx%d\n", what.c_str(), worst, ours.width,
              ours.height);
  EXPECT_LE(worst, tol) << what;
}

void expect_matches_opencv_brown(const LensModel& lens, const GeometryOptions& opt,
                                 const std::string& what) {
  const OutputGeometry g = make_output_geometry(lens, opt);
  const DenseMap ours = compute_backward_map(lens, g);
  const cv::Mat d(1, 8, CV_64F, const_cast<double*>(lens.brown.data()));
  cv::Mat mx, my;
  cv::initUndistortRectifyMap(camera_mat(lens.camera), d, cv::Mat(), camera_mat(g.camera),
                              cv::Size(g.width, g.height), CV_32FC1, mx, my);
  expect_maps_match(ours, mx, my, 1e-3, what);
}

void expect_matches_opencv_fisheye(const LensModel& lens, const GeometryOptions& opt,
                                   const std::string& what) {
  const OutputGeometry g = make_output_geometry(lens, opt);
  const DenseMap ours = compute_backward_map(lens, g);
  const cv::Mat d(1, 4, CV_64F, const_cast<double*>(lens.fisheye.data()));
  cv::Mat mx, my;
  cv::fisheye::initUndistortRectifyMap(camera_mat(lens.camera), d, cv::Mat::eye(3, 3, CV_64F),
                                       camera_mat(g.camera), cv::Size(g.width, g.height), CV_32FC1,
                                       mx, my);
  expect_maps_match(ours, mx, my, 1e-3, what);
}

GeometryOptions with_alpha(double a) {
  GeometryOptions o;
  o.alpha = a;
  return o;
}

const CameraMatrix kHd{1000, 1000, 959.5, 539.5};

TEST(BackwardMapOpenCV, BrownLeftIntrinsics) {
  const LensModel lens = left_intrinsics();
  expect_matches_opencv_brown(lens, {}, "left_intrinsics default");
  expect_matches_opencv_brown(lens, with_alpha(0), "left_intrinsics alpha 0");
  expect_matches_opencv_brown(lens, with_alpha(1), "left_intrinsics alpha 1");
  expect_matches_opencv_brown(lens, with_alpha(0.5), "left_intrinsics alpha 0.5");
}

TEST(BackwardMapOpenCV, BrownBarrel1080p) {
  const LensModel lens = brown(1920, 1080, kHd, {-0.3, 0.1, 0, 0, 0, 0, 0, 0});
  expect_matches_opencv_brown(lens, {}, "barrel default");
  expect_matches_opencv_brown(lens, with_alpha(0), "barrel alpha 0");
  expect_matches_opencv_brown(lens, with_alpha(1), "barrel alpha 1");
}

TEST(BackwardMapOpenCV, BrownPincushionTangentialRational) {
  expect_matches_opencv_brown(brown(1280, 720, {900, 900, 640, 360}, {0.2, 0.05, 0, 0, 0, 0, 0, 0}),
                              {}, "pincushion");
  expect_matches_opencv_brown(
      brown(1280, 720, {900, 905, 652.3, 351.8}, {-0.1, 0.02, 0.002, -0.0015, 0, 0, 0, 0}), {},
      "tangential");
  const LensModel rational =
      brown(1280, 960, {700, 700, 645, 475}, {0.5, 0.1, 0.001, 0.0005, 0.02, 0.6, 0.15, 0.03});
  expect_matches_opencv_brown(rational, {}, "rational");
  expect_matches_opencv_brown(rational, with_alpha(1), "rational alpha 1");
  GeometryOptions bigger;
  bigger.width = 1600;
  bigger.height = 1000;
  bigger.camera = CameraMatrix{650, 640, 800, 500};
  expect_matches_opencv_brown(rational, bigger, "rational explicit camera 1600x1000");
}

TEST(BackwardMapOpenCV, BrownAlphaUsesGetOptimalNewCameraMatrix) {
  const LensModel lens = left_intrinsics();
  const cv::Mat d(1, 8, CV_64F, const_cast<double*>(lens.brown.data()));
  for (double alpha : {0.0, 1.0}) {
    const cv::Mat nk = cv::getOptimalNewCameraMatrix(camera_mat(lens.camera), d, cv::Size(640, 480),
                                                     alpha, cv::Size(800, 600), nullptr, false);
    GeometryOptions o = with_alpha(alpha);
    o.width = 800;
    o.height = 600;
    const OutputGeometry g = make_output_geometry(lens, o);
    EXPECT_EQ(g.width, 800);
    EXPECT_EQ(g.height, 600);
    EXPECT_DOUBLE_EQ(g.camera.fx, nk.at<double>(0, 0));
    EXPECT_DOUBLE_EQ(g.camera.fy, nk.at<double>(1, 1));
    EXPECT_DOUBLE_EQ(g.camera.cx, nk.at<double>(0, 2));
    EXPECT_DOUBLE_EQ(g.camera.cy, nk.at<double>(1, 2));
  }
}

TEST(BackwardMapOpenCV, Fisheye) {
  const LensModel a = fisheye(1280, 960, {600, 600, 640, 480}, {0.05, -0.01, 0.002, -0.0005});
  expect_matches_opencv_fisheye(a, {}, "fisheye a default");
  expect_matches_opencv_fisheye(a, with_alpha(0), "fisheye a alpha 0");
  expect_matches_opencv_fisheye(a, with_alpha(1), "fisheye a alpha 1");
  expect_matches_opencv_fisheye(
      fisheye(1920, 1080, {900, 900, 955, 535}, {-0.03, 0.01, -0.005, 0.001}), {},
      "fisheye b 1080p");
  expect_matches_opencv_fisheye(fisheye(800, 600, {420, 410, 410, 290}, {0.2, 0.05, -0.02, 0.003}),
                                {}, "fisheye c anisotropic");
}

TEST(OutputGeometry, DefaultsAndOptions) {
  const LensModel lens = brown(1920, 1080, kHd, {-0.3, 0.1, 0, 0, 0, 0, 0, 0});
  OutputGeometry g = make_output_geometry(lens, {});
  EXPECT_EQ(g.width, 1920);
  EXPECT_EQ(g.height, 1080);
  EXPECT_EQ(g.camera.fx, 1000);
  EXPECT_EQ(g.camera.cx, 959.5);
  GeometryOptions size_only;  // size alone keeps the camera matrix as given
  size_only.width = 640;
  size_only.height = 480;
  g = make_output_geometry(lens, size_only);
  EXPECT_EQ(g.width, 640);
  EXPECT_EQ(g.height, 480);
  EXPECT_EQ(g.camera.cx, 959.5);
  EXPECT_EQ(g.camera.cy, 539.5);
  GeometryOptions cam;
  cam.camera = CameraMatrix{500, 510, 100, 200};
  g = make_output_geometry(lens, cam);
  EXPECT_EQ(g.camera.fy, 510);
  EXPECT_EQ(g.camera.cy, 200);
  EXPECT_EQ(g.width, 1920);
  // Radial default: same pixel grid (fx = fy = 1, principal point at the centre of distortion).
  g = make_output_geometry(radial(1280, 960, 588.5, 462.25, {1.0}), {});
  EXPECT_EQ(g.camera.fx, 1);
  EXPECT_EQ(g.camera.fy, 1);
  EXPECT_EQ(g.camera.cx, 588.5);
  EXPECT_EQ(g.camera.cy, 462.25);
}

void expect_usage_error(const LensModel& lens, const GeometryOptions& o, const char* needle) {
  try {
    make_output_geometry(lens, o);
    ADD_FAILURE() << "expected ldc::Error containing '" << needle << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kUsage);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(OutputGeometry, RejectsBadOptions) {
  const LensModel lens = brown(1920, 1080, kHd, {-0.3, 0.1, 0, 0, 0, 0, 0, 0});
  expect_usage_error(lens, with_alpha(-0.01), "outside [0, 1]");
  expect_usage_error(lens, with_alpha(1.5), "outside [0, 1]");
  expect_usage_error(lens, with_alpha(std::nan("")), "outside [0, 1]");
  GeometryOptions both = with_alpha(0.5);
  both.camera = kHd;
  expect_usage_error(lens, both, "not both");
  GeometryOptions half;
  half.width = 100;
  expect_usage_error(lens, half, "both width and height");
  GeometryOptions zero;
  zero.width = 0;
  zero.height = 10;
  expect_usage_error(lens, zero, "must be positive");
  GeometryOptions bad_cam;
  bad_cam.camera = CameraMatrix{0, 1, 0, 0};
  expect_usage_error(lens, bad_cam, "fx, fy > 0");
  LensModel no_size = radial(0, 0, 10, 10, {1.0});
  expect_usage_error(no_size, {}, "--in-size");
}

TEST(OutputGeometry, RadialAlphaHandComputed) {
  // r_d = 0.5 r_u: undistorted offset = 2 x source offset. Source frame 0..101 x 0..51 (OpenCV's
  // sampled extent), CoD (50, 25): undistorted x in [-100, 102], y in [-50, 52] (inner = outer).
  // fx = (101-1)/202, cx = fx*100; fy = (51-1)/102, cy = fy*50.
  const LensModel lens = radial(101, 51, 50, 25, {0.5});
  for (double alpha : {0.0, 0.3, 1.0}) {
    const OutputGeometry g = make_output_geometry(lens, with_alpha(alpha));
    EXPECT_NEAR(g.camera.fx, 0.49504950495049505, 1e-12) << alpha;
    EXPECT_NEAR(g.camera.cx, 49.504950495049506, 1e-10) << alpha;
    EXPECT_NEAR(g.camera.fy, 0.49019607843137253, 1e-12) << alpha;
    EXPECT_NEAR(g.camera.cy, 24.509803921568626, 1e-10) << alpha;
  }
}

// alpha = 0: every output pixel has a source inside the (sampled) source frame; alpha = 1: every
// source boundary point lands inside the output, and the extremes touch the output's edges.
void expect_alpha_properties(const LensModel& lens, const std::string& what) {
  const OutputGeometry g0 = make_output_geometry(lens, with_alpha(0));
  const DenseMap m0 = compute_backward_map(lens, g0);
  for (std::size_t i = 0; i < m0.x.size(); ++i) {
    ASSERT_TRUE(m0.valid(i)) << what;
    ASSERT_GE(m0.x[i], -0.5) << what << " alpha 0, output index " << i;
    ASSERT_LE(m0.x[i], lens.image_width + 0.5) << what << " alpha 0, output index " << i;
    ASSERT_GE(m0.y[i], -0.5) << what << " alpha 0, output index " << i;
    ASSERT_LE(m0.y[i], lens.image_height + 0.5) << what << " alpha 0, output index " << i;
  }
  const OutputGeometry g1 = make_output_geometry(lens, with_alpha(1));
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (int s = 0; s <= 400; ++s) {
    const double t = s / 400.0;
    const double pts[4][2] = {{t * lens.image_width, 0},
                              {t * lens.image_width, 1.0 * lens.image_height},
                              {0, t * lens.image_height},
                              {1.0 * lens.image_width, t * lens.image_height}};
    for (const auto& p : pts) {
      double xn = 0, yn = 0;
      ASSERT_TRUE(undistort_point(lens, p[0], p[1], &xn, &yn)) << what;
      const double u = g1.camera.fx * xn + g1.camera.cx, v = g1.camera.fy * yn + g1.camera.cy;
      umin = std::min(umin, u);
      umax = std::max(umax, u);
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
  }
  EXPECT_NEAR(umin, 0, 1e-6) << what;
  EXPECT_NEAR(umax, g1.width - 1, 1e-6) << what;
  EXPECT_NEAR(vmin, 0, 1e-6) << what;
  EXPECT_NEAR(vmax, g1.height - 1, 1e-6) << what;
}

TEST(OutputGeometry, AlphaPropertiesFisheyeAndRadial) {
  expect_alpha_properties(fisheye(1280, 960, {600, 600, 640, 480}, {0.05, -0.01, 0.002, -0.0005}),
                          "fisheye");
  expect_alpha_properties(radial(1280, 800, 588.692801577, 462.092631791,
                                 {1.00227490554, -2.99523692178e-05, 8.99519088e-08,
                                  -1.57066461911e-10, 8.08880211618e-14}),
                          "discorpy coef_dot_05");
  expect_alpha_properties(radial(1280, 960, 646, 480, {1.0, 1e-4, 5e-7, 2e-10, 2.4e-12},
                                 MapDirection::kDistortedToUndistorted),
                          "discorpy forward (percy hazcam)");
}

TEST(BackwardMapRadial, HandComputedPixels) {
  // Default geometry: output pixel (u, v) -> offset (u - 100, v - 50). Pixel (160, 130): offset
  // (60, 80), r = 100, factor 1 - 0.01 + 0.002 = 0.992 -> source (159.52, 129.36).
  const LensModel lens = radial(320, 240, 100, 50, {1.0, -1e-4, 2e-7});
  const DenseMap m = compute_backward_map(lens, make_output_geometry(lens, {}));
  ASSERT_EQ(m.width, 320);
  ASSERT_EQ(m.height, 240);
  EXPECT_NEAR(m.x[m.index(160, 130)], 159.52, 1e-12);
  EXPECT_NEAR(m.y[m.index(160, 130)], 129.36, 1e-12);
  EXPECT_DOUBLE_EQ(m.x[m.index(100, 50)], 100);
  EXPECT_DOUBLE_EQ(m.y[m.index(100, 50)], 50);
}

TEST(BackwardMapRadial, ForwardModelInvertedPerPixel) {
  // Forward r_u = r_d (1 + 1e-4 r_d): r_d = 100 <-> r_u = 101. CoD (99.4, 49.2): pixel (160, 130)
  // is offset (60.6, 80.8), r_u = 101, so the source is CoD + (60, 80) = (159.4, 129.2).
  const LensModel lens =
      radial(320, 240, 99.4, 49.2, {1.0, 1e-4}, MapDirection::kDistortedToUndistorted);
  const DenseMap m = compute_backward_map(lens, make_output_geometry(lens, {}));
  EXPECT_NEAR(m.x[m.index(160, 130)], 159.4, 1e-9);
  EXPECT_NEAR(m.y[m.index(160, 130)], 129.2, 1e-9);
}

// The model error names the model, the largest valid radius and the radius needed, suggests --clip.
void expect_fold_error(const LensModel& lens, const OutputGeometry& g, const char* valid_radius,
                       const char* needed_radius, const char* reason) {
  try {
    compute_backward_map(lens, g);
    ADD_FAILURE() << "expected a fold error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.code(), Error::kModel) << msg;
    EXPECT_NE(msg.find(lens_kind_name(lens.kind)), std::string::npos) << msg;
    EXPECT_NE(msg.find(std::string("largest valid radius is ") + valid_radius), std::string::npos)
        << msg;
    EXPECT_NE(msg.find(std::string("needs radius ") + needed_radius), std::string::npos) << msg;
    EXPECT_NE(msg.find("--clip"), std::string::npos) << msg;
    EXPECT_NE(msg.find(reason), std::string::npos) << msg;
  }
}

// Clip mode: NaN exactly beyond `limit` (model units), finite inside.
void expect_clipped(const LensModel& lens, const OutputGeometry& g, double limit) {
  MapOptions clip;
  clip.clip_invalid = true;
  const DenseMap m = compute_backward_map(lens, g, clip);
  std::size_t nan_count = 0;
  for (int v = 0; v < g.height; ++v) {
    for (int u = 0; u < g.width; ++u) {
      const double r = std::hypot((u - g.camera.cx) / g.camera.fx, (v - g.camera.cy) / g.camera.fy);
      const std::size_t i = m.index(u, v);
      if (std::fabs(r - limit) < 1e-9) continue;  // on the boundary itself: either is fine
      ASSERT_EQ(m.valid(i), r < limit) << "pixel (" << u << ", " << v << ") radius " << r;
      if (!m.valid(i)) ++nan_count;
    }
  }
  EXPECT_GT(nan_count, 0u);
}

TEST(BackwardMapValidity, BrownFoldRefusesAndClips) {
  // r - 0.3 r^3 folds at 1/sqrt(0.9) = 1.0540925533894598; the 1080p corner needs
  // hypot(959.5, 539.5)/1000 = 1.1007726831639673.
  const LensModel lens = brown(1920, 1080, kHd, {-0.3, 0, 0, 0, 0, 0, 0, 0});
  const OutputGeometry g = make_output_geometry(lens, {});
  expect_fold_error(lens, g, "1.054092553", "1.100772683", "stops increasing");
  expect_clipped(lens, g, 1.0540925533894598);
}

TEST(BackwardMapValidity, RationalRootRefusesAndClips) {
  // 1 - 0.5 r^2 = 0 at sqrt(2) = 1.4142135623730951; fx = 500 corner needs 2.2015453663279345.
  const LensModel lens = brown(1920, 1080, {500, 500, 959.5, 539.5}, {0, 0, 0, 0, 0, -0.5, 0, 0});
  const OutputGeometry g = make_output_geometry(lens, {});
  expect_fold_error(lens, g, "1.414213562", "2.201545366", "denominator");
  expect_clipped(lens, g, 1.4142135623730951);
}

TEST(BackwardMapValidity, FisheyeFoldRefusesAndClips) {
  // theta_d' = 1 - 0.6 theta^2 = 0 at theta = 1.2909944487358056, r = tan = 3.4801996880611052;
  // corner of 1280x960 with fx = 200 needs hypot(639.5, 479.5)/200 = 3.9965000312773675
  const LensModel lens = fisheye(1280, 960, {200, 200, 639.5, 479.5}, {-0.2, 0, 0, 0});
  const OutputGeometry g = make_output_geometry(lens, {});
  expect_fold_error(lens, g, "3.480199688", "3.996500031", "theta_d");
  expect_clipped(lens, g, 3.4801996880611052);
}

TEST(BackwardMapValidity, RadialFoldRefusesAndClips) {
  // r - 1e-6 r^3 folds at sqrt(1/3e-6) = 577.3502691896257 px; corner needs hypot(640, 480) = 800.
  const LensModel lens = radial(1281, 961, 640, 480, {1.0, 0, -1e-6});
  const OutputGeometry g = make_output_geometry(lens, {});
  expect_fold_error(lens, g, "577.3502692", "800 ", "stops increasing");
  expect_clipped(lens, g, 577.3502691896257);
  // The forward model r_u = r_d - 1e-6 r_d^3 reaches at most 384.9001794597505 px.
  const LensModel fwd =
      radial(1281, 961, 640, 480, {1.0, 0, -1e-6}, MapDirection::kDistortedToUndistorted);
  expect_fold_error(fwd, g, "384.9001795", "800 ", "stops increasing");
  expect_clipped(fwd, g, 384.9001794597505);
}

// ---- external maps
// ---------------------------------------------------------------------------------

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(LDC_BINARY_DIR) / "test_output" / "test_backward_map";
  fs::create_directories(dir);
  return (dir / name).string();
}

cv::Mat ramp(int w, int h, int type, double scale, double offset) {
  cv::Mat m(h, w, CV_64F);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) m.at<double>(v, u) = offset + scale * (u + 0.25 * v);
  cv::Mat out;
  m.convertTo(out, type);
  return out;
}

void expect_input_error(const std::string& px, const std::string& py, const std::string& names,
                        const char* needle) {
  try {
    load_external_map(px, py);
    ADD_FAILURE() << "expected ldc::Error for " << px << ", " << py;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.code(), Error::kInput) << msg;
    EXPECT_NE(msg.find(names), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  }
}

TEST(ExternalMap, FileStorageFormats) {
  const cv::Mat mx = ramp(7, 5, CV_32F, 1.5, 0.25), my = ramp(7, 5, CV_64F, -0.5, 3);
  for (const char* ext : {".yml", ".xml", ".json"}) {
    const std::string path = scratch(std::string("both") + ext);
    {
      cv::FileStorage f(path, cv::FileStorage::WRITE);
      f << "map_y" << my << "map_x" << mx;  // order must not matter: named nodes win
    }
    const DenseMap m = load_external_map(path, path);
    ASSERT_EQ(m.width, 7) << ext;
    ASSERT_EQ(m.height, 5) << ext;
    EXPECT_DOUBLE_EQ(m.x[m.index(3, 2)], 0.25 + 1.5 * 3.5) << ext;  // exact in float
    EXPECT_DOUBLE_EQ(m.y[m.index(3, 2)], 3 - 0.5 * 3.5) << ext;
  }
  // Separate files with arbitrary node names: the first top-level matrix is taken.
  const std::string px = scratch("only_x.yml"), py = scratch("only_y.yml");
  {
    cv::FileStorage f(px, cv::FileStorage::WRITE);
    f << "comment"
      << "not a matrix"
      << "foo" << mx;
  }
  {
    cv::FileStorage f(py, cv::FileStorage::WRITE);
    f << "bar" << my;
  }
  const DenseMap m = load_external_map(px, py);
  EXPECT_DOUBLE_EQ(m.x[m.index(6, 4)], 0.25 + 1.5 * 7);
  EXPECT_DOUBLE_EQ(m.y[m.index(0, 0)], 3);
}

TEST(ExternalMap, FloatTiffAndNonFinite) {
  cv::Mat mx = ramp(9, 4, CV_32F, 1, 0), my = ramp(9, 4, CV_32F, 2, 1);
  mx.at<float>(1, 2) = std::nanf("");
  const std::string px = scratch("x.tif"), py = scratch("y.tiff");
  ASSERT_TRUE(cv::imwrite(px, mx));
  ASSERT_TRUE(cv::imwrite(py, my));
  const DenseMap m = load_external_map(px, py);
  ASSERT_EQ(m.width, 9);
  ASSERT_EQ(m.height, 4);
  EXPECT_DOUBLE_EQ(m.x[m.index(8, 3)], 8.75);
  EXPECT_DOUBLE_EQ(m.y[m.index(8, 3)], 1 + 2 * 8.75);
  EXPECT_FALSE(m.valid(m.index(2, 1)));
  EXPECT_TRUE(std::isnan(m.y[m.index(2, 1)]));  // both coordinates marked
}

TEST(ExternalMap, ClearErrors) {
  const std::string px = scratch("e_x.tif"), py_small = scratch("e_y_small.tif");
  ASSERT_TRUE(cv::imwrite(px, ramp(9, 4, CV_32F, 1, 0)));
  ASSERT_TRUE(cv::imwrite(py_small, ramp(8, 4, CV_32F, 1, 0)));
  expect_input_error(px, py_small, "e_y_small.tif", "same size");
  const std::string p8 = scratch("e_8u.tif");
  ASSERT_TRUE(cv::imwrite(p8, cv::Mat(4, 9, CV_8UC1, cv::Scalar(7))));
  expect_input_error(px, p8, "e_8u.tif", "CV_8UC1");
  const std::string p2c = scratch("e_2c.yml");
  {
    cv::FileStorage f(p2c, cv::FileStorage::WRITE);
    f << "map_x" << cv::Mat(4, 9, CV_32FC2, cv::Scalar(1, 2));
  }
  expect_input_error(p2c, px, "e_2c.yml", "CV_32FC2");
  const std::string none = scratch("e_none.yml");
  {
    cv::FileStorage f(none, cv::FileStorage::WRITE);
    f << "answer" << 42;
  }
  expect_input_error(none, px, "e_none.yml", "no matrix found");
  expect_input_error(scratch("missing.tif"), px, "missing.tif", "cannot open");
  expect_input_error(scratch("map.png"), px, "map.png", "unknown map file type");
  const std::string garbage = scratch("e_garbage.yml");
  {
    FILE* f = std::fopen(garbage.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("%YAML:1.0\nmap_x: [1, 2\n", f);
    std::fclose(f);
  }
  expect_input_error(garbage, px, "e_garbage.yml", "");
}

}  // namespace
}  // namespace ldc

// SPDX-License-Identifier: Apache-2.0
// Multi-view chessboard calibration (OpenCV detection + pinhole/Brown, rational or fisheye fit).
#include "calib/chessboard_calibrator.h"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "calib/overlay.h"
#include "host/util/error.h"
#include "host/util/file_util.h"
#include "host/util/image_io.h"
#include "host/util/stats.h"

namespace ldc {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string join(const std::vector<std::string>& items, std::size_t max_items = 20) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < max_items; ++i) {
    if (i) out += ", ";
    out += items[i];
  }
  if (items.size() > max_items) out += ", ... (" + std::to_string(items.size()) + " in all)";
  return out;
}

std::vector<std::string> flag_names(ChessboardModel model, int flags) {
  std::vector<std::pair<int, const char*>> table;
  if (model == ChessboardModel::kFisheye) {
    table = {{cv::fisheye::CALIB_USE_INTRINSIC_GUESS, "CALIB_USE_INTRINSIC_GUESS"},
             {cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC, "CALIB_RECOMPUTE_EXTRINSIC"},
             {cv::fisheye::CALIB_CHECK_COND, "CALIB_CHECK_COND"},
             {cv::fisheye::CALIB_FIX_SKEW, "CALIB_FIX_SKEW"},
             {cv::fisheye::CALIB_FIX_K1, "CALIB_FIX_K1"},
             {cv::fisheye::CALIB_FIX_K2, "CALIB_FIX_K2"},
             {cv::fisheye::CALIB_FIX_K3, "CALIB_FIX_K3"},
             {cv::fisheye::CALIB_FIX_K4, "CALIB_FIX_K4"},
             {cv::fisheye::CALIB_FIX_PRINCIPAL_POINT, "CALIB_FIX_PRINCIPAL_POINT"}};
  } else {
    table = {{cv::CALIB_USE_INTRINSIC_GUESS, "CALIB_USE_INTRINSIC_GUESS"},
             {cv::CALIB_FIX_ASPECT_RATIO, "CALIB_FIX_ASPECT_RATIO"},
             {cv::CALIB_FIX_PRINCIPAL_POINT, "CALIB_FIX_PRINCIPAL_POINT"},
             {cv::CALIB_ZERO_TANGENT_DIST, "CALIB_ZERO_TANGENT_DIST"},
             {cv::CALIB_FIX_K1, "CALIB_FIX_K1"},
             {cv::CALIB_FIX_K2, "CALIB_FIX_K2"},
             {cv::CALIB_FIX_K3, "CALIB_FIX_K3"},
             {cv::CALIB_RATIONAL_MODEL, "CALIB_RATIONAL_MODEL"}};
  }
  std::vector<std::string> names;
  for (const auto& [bit, name] : table)
    if (flags & bit) names.emplace_back(name);
  return names;
}

cv::Mat to_gray8(const cv::Mat& image) {
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  } else {
    gray = image;
  }
  if (gray.depth() != CV_8U) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(gray, &lo, &hi);
    gray.convertTo(gray, CV_8U, hi > lo ? 255.0 / (hi - lo) : 1.0,
                   hi > lo ? -lo * 255.0 / (hi - lo) : 0);
  }
  return gray;
}

/// Smallest distance between row or column neighbours of a detected corner grid.
double min_corner_spacing(const std::vector<cv::Point2f>& corners, cv::Size pattern) {
  double spacing = 1e9;
  auto at = [&](int c, int r) {
    return corners[static_cast<std::size_t>(r) * static_cast<std::size_t>(pattern.width) +
                   static_cast<std::size_t>(c)];
  };
  for (int r = 0; r < pattern.height; ++r) {
    for (int c = 0; c < pattern.width; ++c) {
      if (c + 1 < pattern.width) spacing = std::min(spacing, cv::norm(at(c + 1, r) - at(c, r)));
      if (r + 1 < pattern.height) spacing = std::min(spacing, cv::norm(at(c, r + 1) - at(c, r)));
    }
  }
  return spacing;
}

/// One fit: model parameters, poses and residuals of the given views.
struct Fit {
  cv::Matx33d k;
  cv::Mat dist;
  std::vector<cv::Vec3d> rvecs, tvecs;
  std::vector<ViewResidual> residuals;
  double rms_px = 0;
};

Fit run_fit(const std::vector<const ChessboardView*>& views, const ChessboardPattern& pattern,
            const ChessboardOptions& options, cv::Size size) {
  const std::vector<cv::Point3f> board = chessboard_object_points(pattern);
  const int flags = opencv_calibration_flags(options);
  Fit fit;
  cv::Mat k;
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    if (options.model == ChessboardModel::kFisheye) {
      std::vector<std::vector<cv::Point3d>> obj;
      std::vector<std::vector<cv::Point2d>> img;
      for (const ChessboardView* v : views) {
        obj.emplace_back(board.begin(), board.end());
        img.emplace_back(v->corners.begin(), v->corners.end());
      }
      cv::Mat d;
      cv::fisheye::calibrate(obj, img, size, k, d, rvecs, tvecs, flags, calibration_criteria());
      fit.dist = d;
    } else {
      std::vector<std::vector<cv::Point3f>> obj(views.size(), board);
      std::vector<std::vector<cv::Point2f>> img;
      for (const ChessboardView* v : views) img.push_back(v->corners);
      cv::Mat d;
      cv::calibrateCamera(obj, img, size, k, d, rvecs, tvecs, flags, calibration_criteria());
      fit.dist = d;
    }
  } catch (const cv::Exception& e) {
    throw Error("chessboard calibration failed in OpenCV: " + std::string(e.what()), Error::kModel);
  }
  k.convertTo(k, CV_64F);
  fit.k = cv::Matx33d(k.ptr<double>());
  fit.dist.convertTo(fit.dist, CV_64F);
  double total_sq = 0;
  std::size_t total_n = 0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    cv::Mat rm, tm;
    rvecs[i].convertTo(rm, CV_64F);
    tvecs[i].convertTo(tm, CV_64F);
    const cv::Vec3d rv(rm.ptr<double>()), tv(tm.ptr<double>());
    std::vector<cv::Point3d> obj(board.begin(), board.end());
    std::vector<cv::Point2d> projected;
    if (options.model == ChessboardModel::kFisheye) {
      cv::fisheye::projectPoints(obj, projected, rv, tv, fit.k, fit.dist);
    } else {
      cv::projectPoints(obj, rv, tv, fit.k, fit.dist, projected);
    }
    ViewResidual r;
    r.source = views[i]->source;
    r.rvec = rv;
    r.tvec = tv;
    r.detected.assign(views[i]->corners.begin(), views[i]->corners.end());
    r.projected = projected;
    double sq = 0;
    for (std::size_t j = 0; j < projected.size(); ++j) {
      const double e2 = (projected[j].x - r.detected[j].x) * (projected[j].x - r.detected[j].x) +
                        (projected[j].y - r.detected[j].y) * (projected[j].y - r.detected[j].y);
      sq += e2;
      r.max_px = std::max(r.max_px, std::sqrt(e2));
    }
    r.rms_px = std::sqrt(sq / static_cast<double>(projected.size()));
    total_sq += sq;
    total_n += projected.size();
    fit.rvecs.push_back(rv);
    fit.tvecs.push_back(tv);
    fit.residuals.push_back(std::move(r));
  }
  fit.rms_px = std::sqrt(total_sq / static_cast<double>(total_n));
  return fit;
}

}  // namespace

std::string chessboard_model_name(ChessboardModel model) {
  return enum_name(kChessboardModelNames, model);
}

ChessboardModel parse_chessboard_model(const std::string& name) {
  return enum_from_name(kChessboardModelNames, name, "chessboard model", true);
}

ChessboardDetector parse_chessboard_detector(const std::string& name) {
  return enum_from_name(kChessboardDetectorNames, name, "chessboard detector", true);
}

cv::Size parse_pattern_size(const std::string& text) {
  int cols = 0, rows = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &cols, &x, &rows, &extra) != 3 ||
      (x != 'x' && x != 'X') || cols < 2 || rows < 2)
    throw Error(
        "bad pattern '" + text + "': expected COLSxROWS inner corners, both >= 2 (e.g. 9x6)",
        Error::kUsage);
  return {cols, rows};
}

ChessboardView detect_chessboard(const cv::Mat& image, cv::Size pattern, const std::string& source,
                                 ChessboardDetector detector) {
  ChessboardView view;
  view.source = source;
  view.width = image.cols;
  view.height = image.rows;
  if (image.empty()) return view;
  const cv::Mat gray = to_gray8(image);
  std::vector<cv::Point2f> corners;
  bool refine = false;
  if (detector == ChessboardDetector::kSectorBased) {
    view.found = cv::findChessboardCornersSB(gray, pattern, corners,
                                             cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_ACCURACY);
    view.detector = "sb";
  } else {
    if (detector == ChessboardDetector::kAuto) {
      view.found =
          cv::findChessboardCornersSB(gray, pattern, corners, cv::CALIB_CB_NORMALIZE_IMAGE);
      view.detector = "sb+subpix";
    }
    if (!view.found) {
      view.found = cv::findChessboardCorners(
          gray, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
      view.detector = "classic+subpix";
    }
    refine = view.found;
  }
  if (refine) {
    // Search window: 0.4 of the smallest corner spacing, capped at OpenCV's usual 11.
    const int half =
        std::clamp(static_cast<int>(0.4 * min_corner_spacing(corners, pattern)), 2, 11);
    cv::cornerSubPix(gray, corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
  }
  if (view.found) {
    view.corners = std::move(corners);
  } else {
    view.detector.clear();
  }
  return view;
}

std::vector<ChessboardView> detect_chessboard_files(const std::vector<std::string>& paths,
                                                    cv::Size pattern, ChessboardDetector detector) {
  std::vector<ChessboardView> views;
  views.reserve(paths.size());
  for (const std::string& path : paths) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw Error(path + ": no such image file", Error::kInput);
    check_image_file(path);  // a truncated view is refused, not detected along the cut
    cv::Mat image;
    try {
      image = cv::imread(path, cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception& e) {
      throw Error(path + ": cannot read image: " + e.what(), Error::kInput);
    }
    if (image.empty())
      throw Error(path + ": cannot read image (missing or not an image)", Error::kInput);
    views.push_back(detect_chessboard(image, pattern, path, detector));
  }
  return views;
}

std::vector<std::string> list_image_files(const std::string& dir) {
  static const std::set<std::string> kExtensions = {".png", ".jpg",  ".jpeg", ".bmp",
                                                    ".tif", ".tiff", ".pgm",  ".ppm"};
  std::vector<std::string> files;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw Error(dir + ": cannot list images: " + ec.message(), Error::kInput);
  for (const fs::directory_entry& entry : it) {
    if (!entry.is_regular_file(ec)) continue;
    if (kExtensions.count(lower(entry.path().extension().string())))
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw Error(dir + ": no image files (png, jpg, jpeg, bmp, tif, tiff, pgm, ppm)", Error::kInput);
  return files;
}

int opencv_calibration_flags(const ChessboardOptions& options) {
  if (options.model == ChessboardModel::kFisheye)
    return cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW;
  int flags = 0;
  if (options.model == ChessboardModel::kRational) flags |= cv::CALIB_RATIONAL_MODEL;
  if (options.zero_tangent) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (options.fix_k3) flags |= cv::CALIB_FIX_K3;
  return flags;
}

cv::TermCriteria calibration_criteria() {
  // More iterations than OpenCV's default (30): LM only accepts error-reducing steps, so the
  // result is never worse than cv::calibrateCamera's default on the same input.
  return cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, DBL_EPSILON);
}

std::vector<cv::Point3f> chessboard_object_points(const ChessboardPattern& pattern) {
  std::vector<cv::Point3f> pts;
  pts.reserve(static_cast<std::size_t>(pattern.cols) * static_cast<std::size_t>(pattern.rows));
  for (int r = 0; r < pattern.rows; ++r)
    for (int c = 0; c < pattern.cols; ++c)
      pts.emplace_back(static_cast<float>(c * pattern.square),
                       static_cast<float>(r * pattern.square), 0.0f);
  return pts;
}

ChessboardCalibration calibrate_chessboard(const std::vector<ChessboardView>& views,
                                           const ChessboardPattern& pattern,
                                           const ChessboardOptions& options) {
  if (pattern.cols < 2 || pattern.rows < 2 || !(pattern.square > 0))
    throw Error("chessboard pattern needs cols, rows >= 2 and square > 0", Error::kUsage);
  const std::size_t n_corners =
      static_cast<std::size_t>(pattern.cols) * static_cast<std::size_t>(pattern.rows);
  const std::string pattern_text =
      std::to_string(pattern.cols) + "x" + std::to_string(pattern.rows);
  ChessboardCalibration result;
  std::vector<const ChessboardView*> found;
  for (const ChessboardView& v : views) {
    if (v.found && v.corners.size() == n_corners) {
      found.push_back(&v);
    } else {
      result.not_found.push_back(v.source);
    }
  }
  const int min_views = std::max(1, options.min_views);
  if (found.empty())
    throw Error(
        "chessboard " + pattern_text + " not found in any of the " + std::to_string(views.size()) +
            " images (--pattern counts inner corners, cols x rows): " + join(result.not_found),
        Error::kInput);
  if (static_cast<int>(found.size()) < min_views)
    throw Error("chessboard " + pattern_text + " found in only " + std::to_string(found.size()) +
                    " of " + std::to_string(views.size()) + " images, at least " +
                    std::to_string(min_views) + " views are needed" +
                    (result.not_found.empty() ? std::string()
                                              : "; not found in: " + join(result.not_found)),
                Error::kInput);
  const cv::Size size(found.front()->width, found.front()->height);
  for (const ChessboardView* v : found)
    if (v->width != size.width || v->height != size.height)
      throw Error(v->source + ": image is " + std::to_string(v->width) + "x" +
                      std::to_string(v->height) + " but " + found.front()->source + " is " +
                      std::to_string(size.width) + "x" + std::to_string(size.height) +
                      " (all views must come from the same camera mode)",
                  Error::kInput);

  Fit fit = run_fit(found, pattern, options, size);
  result.rms_before_drop_px = fit.rms_px;
  std::vector<double> errs;
  for (const ViewResidual& r : fit.residuals) errs.push_back(r.rms_px);
  const double med = median(errs);
  std::vector<double> dev;
  for (double e : errs) dev.push_back(std::abs(e - med));
  const double mad = median(dev);
  result.median_view_rms_px = med;
  result.outlier_threshold_px =
      std::max(options.outlier_factor * med, med + options.outlier_mad_k * kMadToSigma * mad);
  std::vector<const ChessboardView*> kept;
  for (std::size_t i = 0; i < fit.residuals.size(); ++i) {
    fit.residuals[i].outlier = fit.residuals[i].rms_px > result.outlier_threshold_px;
    if (!fit.residuals[i].outlier) kept.push_back(found[i]);
  }
  std::vector<ViewResidual> residuals = fit.residuals;
  if (options.drop_outliers && kept.size() < found.size()) {
    if (static_cast<int>(kept.size()) < min_views)
      throw Error("dropping the " + std::to_string(found.size() - kept.size()) +
                      " outlier views would leave " + std::to_string(kept.size()) +
                      " views, at least " + std::to_string(min_views) + " are needed",
                  Error::kInput);
    Fit refit = run_fit(kept, pattern, options, size);
    std::size_t j = 0;
    for (ViewResidual& r : residuals) {
      if (r.outlier) {
        r.used = false;
      } else {
        const bool outlier = r.outlier;
        r = refit.residuals[j++];
        r.outlier = outlier;
      }
    }
    fit.k = refit.k;
    fit.dist = refit.dist;
    fit.rms_px = refit.rms_px;
  }
  result.views = std::move(residuals);
  result.rms_px = fit.rms_px;
  result.flags = opencv_calibration_flags(options);

  LensModel& lens = result.lens;
  lens.kind = options.model == ChessboardModel::kFisheye ? LensKind::kFisheye : LensKind::kBrown;
  lens.direction = MapDirection::kUndistortedToDistorted;
  lens.image_width = size.width;
  lens.image_height = size.height;
  lens.camera = {fit.k(0, 0), fit.k(1, 1), fit.k(0, 2), fit.k(1, 2)};
  const double* d = fit.dist.ptr<double>();
  const std::size_t nd = fit.dist.total();
  if (options.model == ChessboardModel::kFisheye) {
    for (std::size_t i = 0; i < 4 && i < nd; ++i) lens.fisheye[i] = d[i];
  } else {
    for (std::size_t i = 0; i < 8 && i < nd; ++i) lens.brown[i] = d[i];
    lens.rational = options.model == ChessboardModel::kRational;
  }

  nlohmann::json per_view = nlohmann::json::array();
  std::vector<std::string> used, dropped;
  for (const ViewResidual& r : result.views) {
    per_view.push_back({{"image", r.source},
                        {"rms_px", r.rms_px},
                        {"max_px", r.max_px},
                        {"outlier", r.outlier},
                        {"used", r.used}});
    (r.used ? used : dropped).push_back(r.source);
  }
  lens.provenance = {
      {"tool", "ldc calibrate chessboard"},
      {"method", options.model == ChessboardModel::kFisheye ? "cv::fisheye::calibrate"
                                                            : "cv::calibrateCamera"},
      {"opencv_version", CV_VERSION},
      {"images", used},
      {"images_dropped", dropped},
      {"images_not_found", result.not_found},
      {"pattern", {{"cols", pattern.cols}, {"rows", pattern.rows}, {"square", pattern.square}}},
      {"model", chessboard_model_name(options.model)},
      {"flags", result.flags},
      {"flag_names", flag_names(options.model, result.flags)},
      {"rms_px", result.rms_px},
      {"rms_before_drop_px", result.rms_before_drop_px},
      {"per_view", per_view},
      {"outlier_rule",
       {{"rule", "view rms > max(factor * median, median + mad_k * 1.4826 * MAD)"},
        {"factor", options.outlier_factor},
        {"mad_k", options.outlier_mad_k},
        {"median_px", result.median_view_rms_px},
        {"threshold_px", result.outlier_threshold_px},
        {"dropped", options.drop_outliers}}},
  };
  return result;
}

nlohmann::json chessboard_report(const ChessboardCalibration& result) {
  nlohmann::json views = nlohmann::json::array();
  for (const ViewResidual& r : result.views) {
    nlohmann::json det = nlohmann::json::array(), proj = nlohmann::json::array();
    for (std::size_t i = 0; i < r.detected.size(); ++i) {
      det.push_back({r.detected[i].x, r.detected[i].y});
      proj.push_back({r.projected[i].x, r.projected[i].y});
    }
    views.push_back({{"image", r.source},
                     {"used", r.used},
                     {"outlier", r.outlier},
                     {"rms_px", r.rms_px},
                     {"max_px", r.max_px},
                     {"rvec", {r.rvec[0], r.rvec[1], r.rvec[2]}},
                     {"tvec", {r.tvec[0], r.tvec[1], r.tvec[2]}},
                     {"detected", det},
                     {"projected", proj}});
  }
  nlohmann::json summary = result.lens.provenance;
  summary.erase("per_view");
  return {
      {"format", "ldc-chessboard-report"},
      {"version", 1},
      {"summary", summary},
      {"camera",
       {{"fx", result.lens.camera.fx},
        {"fy", result.lens.camera.fy},
        {"cx", result.lens.camera.cx},
        {"cy", result.lens.camera.cy}}},
      {"distortion", result.lens.kind == LensKind::kFisheye ? nlohmann::json(result.lens.fisheye)
                                                            : nlohmann::json(result.lens.brown)},
      {"views", views}};
}

std::vector<std::string> write_chessboard_overlays(const ChessboardCalibration& result,
                                                   const std::string& dir) {
  make_directories(dir);
  std::vector<double> lengths;
  for (const ViewResidual& r : result.views)
    for (std::size_t i = 0; i < r.detected.size(); ++i)
      lengths.push_back(
          std::hypot(r.projected[i].x - r.detected[i].x, r.projected[i].y - r.detected[i].y));
  const double diag = std::hypot(result.lens.image_width, result.lens.image_height);
  const double scale = choose_residual_scale(lengths, 0.04 * diag);
  std::vector<std::string> written;
  std::set<std::string> names;
  for (const ViewResidual& r : result.views) {
    const cv::Mat image = cv::imread(r.source, cv::IMREAD_COLOR);
    if (image.empty())
      throw Error(r.source + ": cannot re-read image for the overlay", Error::kInput);
    std::string stem = fs::path(r.source).stem().string();
    while (!names.insert(stem).second) stem += "_";
    OverlayContent content;
    content.detected = r.detected;
    content.predicted = r.projected;
    content.scale = scale;
    char line[160];
    std::snprintf(line, sizeof line, "%s: view rms %.3f px, max %.3f px%s%s",
                  fs::path(r.source).filename().string().c_str(), r.rms_px, r.max_px,
                  r.outlier ? "  OUTLIER" : "", r.used ? "" : " (dropped)");
    content.caption.emplace_back(line);
    std::snprintf(line, sizeof line, "all views rms %.3f px (%s)", result.rms_px,
                  result.lens.provenance.value("model", std::string("?")).c_str());
    content.caption.emplace_back(line);
    content.highlight = r.outlier;
    const std::string path = (fs::path(dir) / (stem + "_overlay.png")).string();
    write_image(path, draw_residual_overlay(image, content));
    written.push_back(path);
  }
  return written;
}

}  // namespace ldc

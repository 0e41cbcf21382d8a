// SPDX-License-Identifier: Apache-2.0
// Dot-target detection: background normalization, binarization, dot selection, sub-pixel centroids.
#include "calib/dots_detect.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "host/util/stats.h"

namespace ldc {
std::string DotDetection::describe() const {
  std::ostringstream s;
  s << "searched " << static_cast<int>(std::lround(valid_fraction * 100.0)) << "% of the "
    << image_width << "x" << image_height << " image for " << dot_polarity_name(polarity)
    << " dots (background sigma " << background.sigma << " px"
    << (background.closing > 1
            ? ", closing " + std::to_string(background.closing * background.factor) + " px"
            : std::string())
    << ", contrast threshold " << threshold << (otsu ? " from Otsu" : " given")
    << "): " << components << " components, rejected " << rejected_border
    << " at the border or shaded, " << rejected_size << " by size (median area " << median_area
    << " px), " << rejected_shape << " by shape, " << rejected_misplaced << " misplaced; "
    << dots.size() << " dots kept";
  return s.str();
}

namespace {

// A horizontal run of above-threshold pixels [x0, x1] on row y, and its union-find parent.
struct Run {
  int y, x0, x1;
  int parent;
};

int find_root(std::vector<Run>& runs, int i) {
  while (runs[static_cast<std::size_t>(i)].parent != i) {
    Run& r = runs[static_cast<std::size_t>(i)];
    r.parent = runs[static_cast<std::size_t>(r.parent)].parent;
    i = r.parent;
  }
  return i;
}

void unite(std::vector<Run>& runs, int a, int b) {
  a = find_root(runs, a);
  b = find_root(runs, b);
  if (a == b) return;
  if (a < b) std::swap(a, b);
  runs[static_cast<std::size_t>(a)].parent = b;
}

// Runs of pixels whose contrast exceeds `threshold` where the background is valid.
template <typename T>
void extract_runs(const cv::Mat& gray, const Background& bg, double floor_value, double threshold,
                  DotPolarity polarity, std::vector<Run>* runs, std::vector<int>* row_start) {
  std::vector<float> limit(static_cast<std::size_t>(gray.cols));
  std::vector<std::uint8_t> on(static_cast<std::size_t>(gray.cols) + 1);
  const auto factor =
      static_cast<float>(polarity == DotPolarity::kDark ? 1.0 - threshold : 1.0 + threshold);
  const auto fl = static_cast<float>(floor_value);
  const bool dark = polarity == DotPolarity::kDark;
  row_start->assign(static_cast<std::size_t>(gray.rows) + 1, 0);
  runs->reserve(static_cast<std::size_t>(gray.rows) * 16);
  for (int y = 0; y < gray.rows; ++y) {
    (*row_start)[static_cast<std::size_t>(y)] = static_cast<int>(runs->size());
    bg.row(y, limit.data());
    for (auto& l : limit)
      l = l < fl ? (dark ? -1.0f : std::numeric_limits<float>::max()) : l * factor;
    const T* gp = gray.ptr<T>(y);
    if (dark) {
      for (int x = 0; x < gray.cols; ++x)
        on[static_cast<std::size_t>(x)] =
            static_cast<float>(gp[x]) < limit[static_cast<std::size_t>(x)];
    } else {
      for (int x = 0; x < gray.cols; ++x)
        on[static_cast<std::size_t>(x)] =
            static_cast<float>(gp[x]) > limit[static_cast<std::size_t>(x)];
    }
    on[static_cast<std::size_t>(gray.cols)] = 0;  // sentinel
    for (int x = 0; x < gray.cols; ++x) {
      if (!on[static_cast<std::size_t>(x)]) continue;
      const int x0 = x;
      while (on[static_cast<std::size_t>(x)]) ++x;
      runs->push_back({y, x0, x - 1, static_cast<int>(runs->size())});
    }
  }
  (*row_start)[static_cast<std::size_t>(gray.rows)] = static_cast<int>(runs->size());
}

struct Component {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
};

// Connected components (8-connectivity) of the runs, with area, bounding box and moments.
std::vector<Component> label_runs(std::vector<Run>& runs, const std::vector<int>& row_start) {
  for (std::size_t y = 1; y + 1 < row_start.size(); ++y) {
    int a = row_start[y - 1];
    const int a_end = row_start[y];
    for (int b = row_start[y]; b < row_start[y + 1]; ++b) {
      const Run& rb = runs[static_cast<std::size_t>(b)];
      while (a < a_end && runs[static_cast<std::size_t>(a)].x1 < rb.x0 - 1) ++a;
      for (int k = a; k < a_end && runs[static_cast<std::size_t>(k)].x0 <= rb.x1 + 1; ++k)
        unite(runs, k, b);
    }
  }
  std::vector<int> slot(runs.size(), -1);
  std::vector<Component> comps;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto root = static_cast<std::size_t>(find_root(runs, static_cast<int>(i)));
    if (slot[root] < 0) {
      slot[root] = static_cast<int>(comps.size());
      comps.emplace_back();
    }
    Component& c = comps[static_cast<std::size_t>(slot[root])];
    const Run& r = runs[i];
    const double n = r.x1 - r.x0 + 1;
    const double sx = 0.5 * n * (r.x0 + r.x1);
    // sum of x^2 for x in [x0, x1]
    auto sq = [](double m) { return m * (m + 1) * (2 * m + 1) / 6.0; };
    const double sxx = sq(r.x1) - sq(r.x0 - 1.0);
    const double y = r.y;
    c.n += n;
    c.sx += sx;
    c.sy += n * y;
    c.sxx += sxx;
    c.syy += n * y * y;
    c.sxy += sx * y;
    c.x0 = std::min(c.x0, r.x0);
    c.x1 = std::max(c.x1, r.x1);
    c.y0 = std::min(c.y0, r.y);
    c.y1 = std::max(c.y1, r.y);
  }
  return comps;
}

// Intensity-weighted centroid over `win`: weights are the contrast above `low`. The background is
// interpolated bilinearly between its values at the window corners (it is smooth at dot scale).
template <typename T>
bool weighted_centroid(const cv::Mat& gray, const Background& bg, const cv::Rect& win,
                       DotPolarity polarity, double low, cv::Point2d* centre) {
  const int x0 = win.x, y0 = win.y, x1 = win.x + win.width - 1, y1 = win.y + win.height - 1;
  const double b00 = bg.at(x0, y0), b10 = bg.at(x1, y0), b01 = bg.at(x0, y1), b11 = bg.at(x1, y1);
  const double iw = 1.0 / std::max(1, x1 - x0), ih = 1.0 / std::max(1, y1 - y0);
  const double sign = polarity == DotPolarity::kDark ? -1.0 : 1.0;
  double sw = 0, swx = 0, swy = 0;
  for (int y = y0; y <= y1; ++y) {
    const double fy = (y - y0) * ih;
    const double bl = b00 + fy * (b01 - b00), br = b10 + fy * (b11 - b10);
    const T* gp = gray.ptr<T>(y);
    for (int x = x0; x <= x1; ++x) {
      const double b = bl + (x - x0) * iw * (br - bl);
      const double w = sign * (static_cast<double>(gp[x]) / b - 1.0) - low;
      if (w <= 0) continue;
      sw += w;
      swx += w * (x - x0);
      swy += w * (y - y0);
    }
  }
  if (!(sw > 0)) return false;
  *centre = {x0 + swx / sw, y0 + swy / sw};
  return true;
}

// One detection pass with a fixed background estimate.
DotDetection detect_pass(const cv::Mat& gray, const BackgroundSpec& spec,
                         const DotDetectOptions& opt) {
  DotDetection det;
  det.image_width = gray.cols;
  det.image_height = gray.rows;
  det.background = spec;
  const Background bg(gray, spec);
  const double floor_value = std::max(bg.bright() * opt.valid_background_fraction, 1e-12);
  const RatioHistogram hist = ratio_histogram(gray, bg, floor_value, 4);
  det.valid_fraction = hist.sampled > 0 ? hist.valid / hist.sampled : 0.0;
  det.polarity = opt.polarity == DotPolarity::kAuto ? polarity_from(hist) : opt.polarity;
  det.otsu = !(opt.threshold > 0);
  det.threshold = det.otsu ? otsu_threshold(contrast_histogram(hist, det.polarity), 1.0 / 256.0)
                           : opt.threshold;
  // A flat image puts Otsu in the noise: require a minimal contrast.
  det.threshold = std::max(det.threshold, 0.02);

  std::vector<Run> runs;
  std::vector<int> row_start;
  switch (gray.depth()) {
    case CV_8U:
      extract_runs<std::uint8_t>(gray, bg, floor_value, det.threshold, det.polarity, &runs,
                                 &row_start);
      break;
    case CV_16U:
      extract_runs<std::uint16_t>(gray, bg, floor_value, det.threshold, det.polarity, &runs,
                                  &row_start);
      break;
    default: {
      cv::Mat f;
      gray.convertTo(f, CV_32F);
      extract_runs<float>(f, bg, floor_value, det.threshold, det.polarity, &runs, &row_start);
    }
  }
  const std::vector<Component> comps = label_runs(runs, row_start);
  det.components = static_cast<int>(comps.size());

  // Half a radius around the thresholded dot holds its blurred rim.
  auto centroid_margin = [](const Component& c) {
    return 1 + static_cast<int>(0.5 * std::sqrt(c.n / CV_PI));
  };
  // A dot is unusable where the background is unlit or changes steeply (a shadow edge crossing
  // the dot biases its centroid): sample it one dot size around the dot's centre.
  auto shaded = [&](const Component& c) {
    const double cx = 0.5 * (c.x0 + c.x1), cy = 0.5 * (c.y0 + c.y1);
    const double dx = c.x1 - c.x0 + 1.0, dy = c.y1 - c.y0 + 1.0;
    const double centre = bg.at(cx, cy);
    double lo = centre, hi = centre;
    for (int k = 0; k < 8; ++k) {
      const double ang = k * CV_PI / 4.0;
      const double b = bg.at(cx + dx * std::cos(ang), cy + dy * std::sin(ang));
      lo = std::min(lo, b);
      hi = std::max(hi, b);
    }
    return lo < floor_value || (hi - lo) > opt.max_shading * centre;
  };

  struct Candidate {
    const Component* c;
    double ratio;
  };
  std::vector<Candidate> cands;
  std::vector<double> areas;
  for (const Component& c : comps) {
    if (c.n < opt.min_area) {
      ++det.rejected_size;
      continue;
    }
    // The centroid window (bounding box grown by `margin`) must lie inside the image.
    const int margin = centroid_margin(c);
    if (c.x0 < margin || c.y0 < margin || c.x1 + margin > gray.cols - 1 ||
        c.y1 + margin > gray.rows - 1 || shaded(c)) {
      ++det.rejected_border;
      continue;
    }
    const double mx = c.sx / c.n, my = c.sy / c.n;
    const double cxx = c.sxx / c.n - mx * mx, cyy = c.syy / c.n - my * my,
                 cxy = c.sxy / c.n - mx * my;
    const double tr = 0.5 * (cxx + cyy);
    const double disc = std::sqrt(std::max(0.0, 0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy));
    const double l1 = tr + disc, l2 = std::max(tr - disc, 1e-12);
    cands.push_back({&c, std::sqrt(l1 / l2)});
    areas.push_back(c.n);
  }
  det.median_area = upper_median(areas);

  // Intensity-weighted centroids of the plausible components (area within a factor
  // kBroadSize of the median): contrast above half the threshold, in the centroid window.
  constexpr double kBroadSize = 4.0;
  const double low = 0.5 * det.threshold;
  std::vector<Dot> dots;
  dots.reserve(cands.size());
  for (const auto& cand : cands) {
    const Component& c = *cand.c;
    if (c.n < det.median_area / kBroadSize || c.n > det.median_area * kBroadSize) {
      ++det.rejected_size;
      continue;
    }
    const int margin = centroid_margin(c);
    const int x0 = c.x0 - margin, y0 = c.y0 - margin, x1 = c.x1 + margin, y1 = c.y1 + margin;
    cv::Point2d centre;
    bool ok = false;
    switch (gray.depth()) {
      case CV_8U:
        ok = weighted_centroid<std::uint8_t>(gray, bg, {x0, y0, x1 - x0 + 1, y1 - y0 + 1},
                                             det.polarity, low, &centre);
        break;
      case CV_16U:
        ok = weighted_centroid<std::uint16_t>(gray, bg, {x0, y0, x1 - x0 + 1, y1 - y0 + 1},
                                              det.polarity, low, &centre);
        break;
      default:
        ok = weighted_centroid<float>(gray, bg, {x0, y0, x1 - x0 + 1, y1 - y0 + 1}, det.polarity,
                                      low, &centre);
    }
    if (!ok) continue;
    dots.push_back({centre.x, centre.y, c.n, cand.ratio});
  }
  std::vector<cv::Point2d> pts;
  pts.reserve(dots.size());
  for (const auto& d : dots) pts.emplace_back(d.x, d.y);
  det.pitch = median_nearest_distance(pts);
  if (det.pitch <= 0 || dots.size() < 2) {
    det.dots = std::move(dots);
    return det;
  }

  // Size and shape against the neighbourhood (dot size varies smoothly over a fisheye or tilted
  // target; a cut, merged or dirty dot differs from its neighbours), then misplaced dots.
  const PointIndex index(pts, det.pitch);
  std::vector<char> drop(dots.size(), 0);
  std::vector<double> local_area(dots.size()), local_ratio(dots.size());
  std::vector<double> na, nr;
  for (std::size_t i = 0; i < dots.size(); ++i) {
    na.clear();
    nr.clear();
    index.for_each_within(pts[i], 2.5 * det.pitch, [&](int j) {
      if (static_cast<std::size_t>(j) == i) return;
      na.push_back(dots[static_cast<std::size_t>(j)].area);
      nr.push_back(dots[static_cast<std::size_t>(j)].axis_ratio);
    });
    const bool enough = na.size() >= 3;
    local_area[i] = enough ? upper_median(na) : det.median_area;
    local_ratio[i] = enough ? upper_median(nr) : 1.0;
    if (std::abs(dots[i].area / local_area[i] - 1.0) > opt.size_ratio) {
      drop[i] = 1;
      ++det.rejected_size;
    } else if (dots[i].axis_ratio > (1.0 + opt.axis_ratio) * std::max(1.0, local_ratio[i])) {
      drop[i] = 2;
      ++det.rejected_shape;
    }
  }
  const double far = (1.0 + opt.pitch_ratio) * det.pitch;
  const double near = std::max(0.0, 1.0 - opt.pitch_ratio) * det.pitch;
  auto badness = [&](std::size_t i) {
    return std::abs(dots[i].area / local_area[i] - 1.0) + dots[i].axis_ratio / local_ratio[i];
  };
  for (std::size_t i = 0; i < dots.size(); ++i) {
    if (drop[i]) continue;
    int nearest = -1;
    double nearest_d = far;
    index.for_each_within(pts[i], far, [&](int j) {
      const auto ju = static_cast<std::size_t>(j);
      if (ju == i || drop[ju] == 1 || drop[ju] == 2) return;
      const double d = cv::norm(pts[ju] - pts[i]);
      if (d < nearest_d) {
        nearest_d = d;
        nearest = j;
      }
    });
    if (nearest < 0) {
      drop[i] = 3;
    } else if (nearest_d < near) {
      const auto ju = static_cast<std::size_t>(nearest);
      drop[badness(i) >= badness(ju) ? i : ju] = 3;
    }
  }
  std::vector<Dot> good;
  good.reserve(dots.size());
  for (std::size_t i = 0; i < dots.size(); ++i) {
    if (drop[i] == 3) ++det.rejected_misplaced;
    if (!drop[i]) good.push_back(dots[i]);
  }
  dots.swap(good);
  det.dots = std::move(dots);
  return det;
}

}  // namespace

DotDetection detect_dots(const cv::Mat& gray_in, const DotDetectOptions& options) {
  cv::Mat gray = gray_in;
  if (gray.channels() == 3) {
    cv::cvtColor(gray_in, gray, cv::COLOR_BGR2GRAY);
  } else if (gray.channels() == 4) {
    cv::cvtColor(gray_in, gray, cv::COLOR_BGRA2GRAY);
  }
  // The passes read 8-bit, 16-bit or float pixels.
  if (gray.depth() != CV_8U && gray.depth() != CV_16U && gray.depth() != CV_32F)
    gray.convertTo(gray, CV_32F);
  if (options.background_sigma > 0) {
    return detect_pass(gray, BackgroundSpec::low_pass(options.background_sigma), options);
  }
  // First pass: measure the dots (size, pitch, polarity) with a coarse background, on a half-size
  // copy when the image is large (a quarter of the work).
  const double diag = std::hypot(gray.cols, gray.rows);
  DotDetection first;
  double scale = 1.0;
  if (std::min(gray.cols, gray.rows) >= 1200) {
    cv::Mat half;
    cv::resize(gray(cv::Rect(0, 0, gray.cols & ~1, gray.rows & ~1)), half,
               cv::Size(gray.cols / 2, gray.rows / 2), 0, 0, cv::INTER_AREA);
    first = detect_pass(half, BackgroundSpec::low_pass(diag / 80.0), options);
    scale = 2.0;
  }
  if (first.dots.size() < 4 || first.pitch <= 0) {
    first = detect_pass(gray, BackgroundSpec::low_pass(diag / 40.0), options);
    scale = 1.0;
  }
  if (first.dots.size() < 4 || first.pitch <= 0) return first;
  const double diameter = 2.0 * scale * std::sqrt(first.median_area / CV_PI);
  return detect_pass(gray, BackgroundSpec::dot_scale(diameter, scale * first.pitch, first.polarity),
                     options);
}

std::vector<cv::Point2d> dot_points(const DotDetection& detection) {
  std::vector<cv::Point2d> pts;
  pts.reserve(detection.dots.size());
  for (const auto& d : detection.dots) pts.emplace_back(d.x, d.y);
  return pts;
}

}  // namespace ldc

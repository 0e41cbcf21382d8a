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
namespace {

// q-quantile (0..1) of v (copied, partially sorted).
double quantile_of(std::vector<float> v, double q) {
  if (v.empty()) return 0.0;
  const auto k =
      static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return static_cast<double>(v[k]);
}

const char* polarity_name(DotPolarity p) {
  switch (p) {
    case DotPolarity::kAuto:
      return "auto";
    case DotPolarity::kDark:
      return "dark";
    case DotPolarity::kBright:
      return "bright";
  }
  return "?";
}

}  // namespace

std::string DotDetection::describe() const {
  std::ostringstream s;
  s << "searched " << static_cast<int>(std::lround(valid_fraction * 100.0)) << "% of the "
    << image_width << "x" << image_height << " image for " << polarity_name(polarity)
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

PointIndex::PointIndex(const std::vector<cv::Point2d>& points, double cell)
    : points_(points), cell_(cell > 0 ? cell : 1.0) {
  if (points.empty()) {
    start_.assign(1, 0);
    return;
  }
  double x1 = points[0].x, y1 = points[0].y;
  x0_ = x1;
  y0_ = y1;
  for (const auto& p : points) {
    x0_ = std::min(x0_, p.x);
    y0_ = std::min(y0_, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  cols_ = static_cast<int>((x1 - x0_) / cell_) + 1;
  rows_ = static_cast<int>((y1 - y0_) / cell_) + 1;
  const auto ncell = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
  std::vector<int> cell_of(points.size());
  start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int cx = static_cast<int>((points[i].x - x0_) / cell_);
    const int cy = static_cast<int>((points[i].y - y0_) / cell_);
    cell_of[i] = cy * cols_ + cx;
    ++start_[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  for (std::size_t k = 0; k < ncell; ++k) start_[k + 1] += start_[k];
  order_.resize(points.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    order_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of[i])]++)] =
        static_cast<int>(i);
  }
}

std::vector<int> PointIndex::within(const cv::Point2d& p, double radius) const {
  std::vector<int> out;
  for_each_within(p, radius, [&](int i) { out.push_back(i); });
  return out;
}

int PointIndex::nearest(const cv::Point2d& p, double radius, int exclude) const {
  int best = -1;
  double best_d2 = radius * radius;
  for_each_within(p, radius, [&](int i) {
    if (i == exclude) return;
    const cv::Point2d d = points_[static_cast<std::size_t>(i)] - p;
    const double d2 = d.dot(d);
    if (d2 <= best_d2) {
      best_d2 = d2;
      best = i;
    }
  });
  return best;
}

double median_nearest_distance(const std::vector<cv::Point2d>& points) {
  if (points.size() < 2) return 0.0;
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  // A cell of about the mean spacing; the search grows until a neighbour is found.
  const double cell = std::max(
      1.0, std::sqrt((x1 - x0 + 1.0) * (y1 - y0 + 1.0) / static_cast<double>(points.size())));
  const PointIndex index(points, cell);
  std::vector<double> nn;
  nn.reserve(points.size());
  const double limit = std::hypot(x1 - x0, y1 - y0) + 1.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (double r = cell;; r *= 2.0) {
      const int j = index.nearest(points[i], r, static_cast<int>(i));
      if (j >= 0) {
        nn.push_back(cv::norm(points[static_cast<std::size_t>(j)] - points[i]));
        break;
      }
      if (r > limit) break;
    }
  }
  return upper_median(nn);
}

BackgroundSpec BackgroundSpec::low_pass(double sigma) {
  BackgroundSpec s;
  s.factor = std::max(1, static_cast<int>(sigma / 4.0));
  s.closing = 0;
  s.sigma = sigma;
  s.polarity = DotPolarity::kAuto;
  return s;
}

BackgroundSpec BackgroundSpec::dot_scale(double dot_diameter, double pitch, DotPolarity polarity) {
  BackgroundSpec s;
  s.factor = std::max(1, static_cast<int>(dot_diameter / 3.0));
  s.closing = (static_cast<int>(std::ceil(dot_diameter / s.factor)) + 2) | 1;
  s.sigma = std::max(1.0, 0.5 * pitch);
  s.polarity = polarity;
  return s;
}

Background::Background(const cv::Mat& gray, const BackgroundSpec& spec)
    : width_(gray.cols), height_(gray.rows) {
  // An integer factor with exact division keeps cv::resize on its fast area-averaging path.
  factor_ = std::clamp(spec.factor, 1, std::max(1, std::min(gray.cols, gray.rows) / 8));
  const int ws = std::max(1, gray.cols / factor_), hs = std::max(1, gray.rows / factor_);
  const cv::Mat roi =
      gray(cv::Rect(0, 0, std::min(gray.cols, ws * factor_), std::min(gray.rows, hs * factor_)));
  cv::Mat reduced;
  if (factor_ > 1) {
    cv::resize(roi, reduced, cv::Size(ws, hs), 0, 0, cv::INTER_AREA);
  } else {
    reduced = roi;
  }
  reduced.convertTo(small_, CV_32F);
  if (spec.closing > 1 && spec.polarity != DotPolarity::kAuto) {
    const cv::Mat kernel =
        cv::getStructuringElement(cv::MORPH_RECT, cv::Size(spec.closing, spec.closing));
    cv::morphologyEx(small_, small_,
                     spec.polarity == DotPolarity::kDark ? cv::MORPH_CLOSE : cv::MORPH_OPEN, kernel,
                     cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  }
  const double s = spec.sigma / factor_;
  if (s > 0) {
    // Pad by point reflection (2 edge - mirror) so a ramp continues as a ramp: a plain mirror
    // would bend the background towards the interior within a few sigma of the border.
    const int pad = std::min(static_cast<int>(std::ceil(3.0 * s)), std::min(ws, hs) - 1);
    cv::Mat padded = small_;
    if (pad > 0) {
      cv::copyMakeBorder(small_, padded, pad, pad, pad, pad, cv::BORDER_REFLECT_101);
      const int pw = padded.cols, phh = padded.rows;
      for (int y = 0; y < phh; ++y) {
        float* row = padded.ptr<float>(y);
        const int ey = std::clamp(y, pad, pad + hs - 1);
        const float* edge_row = padded.ptr<float>(ey);
        for (int x = 0; x < pw; ++x) {
          const int ex = std::clamp(x, pad, pad + ws - 1);
          if (ex == x && ey == y) continue;
          // Reflect through the nearest edge point in each direction that is outside.
          const float e = edge_row[ex];
          const float mirrored_x = ex == x ? e : padded.ptr<float>(ey)[2 * ex - x];
          const float mirrored_y = ey == y ? e : padded.ptr<float>(2 * ey - y)[ex];
          row[x] = (2.0f * e - mirrored_x) + (2.0f * e - mirrored_y) - e;
        }
      }
    }
    cv::GaussianBlur(padded, padded, cv::Size(0, 0), s, s, cv::BORDER_REPLICATE);
    small_ = padded(cv::Rect(pad, pad, ws, hs)).clone();
  }
  bright_ = quantile_of(std::vector<float>(small_.begin<float>(), small_.end<float>()), 0.99);
  col_index_.resize(static_cast<std::size_t>(width_));
  col_weight_.resize(static_cast<std::size_t>(width_));
  for (int x = 0; x < width_; ++x) {
    const double u = std::clamp((x + 0.5) / factor_ - 0.5, 0.0, static_cast<double>(ws - 1));
    const int u0 = std::min(static_cast<int>(u), std::max(0, ws - 2));
    col_index_[static_cast<std::size_t>(x)] = u0;
    col_weight_[static_cast<std::size_t>(x)] = ws > 1 ? static_cast<float>(u - u0) : 0.0f;
  }
}

void Background::row(int y, float* out) const {
  const int hs = small_.rows, ws = small_.cols;
  const double v = std::clamp((y + 0.5) / factor_ - 0.5, 0.0, static_cast<double>(hs - 1));
  const int v0 = std::min(static_cast<int>(v), std::max(0, hs - 2));
  const int v1 = std::min(v0 + 1, hs - 1);
  const auto wv = static_cast<float>(v - v0);
  const float* r0 = small_.ptr<float>(v0);
  const float* r1 = small_.ptr<float>(v1);
  std::vector<float> mixed(static_cast<std::size_t>(ws) + 1);
  for (int u = 0; u < ws; ++u) mixed[static_cast<std::size_t>(u)] = r0[u] + wv * (r1[u] - r0[u]);
  mixed[static_cast<std::size_t>(ws)] = mixed[static_cast<std::size_t>(ws - 1)];
  for (int x = 0; x < width_; ++x) {
    const auto u = static_cast<std::size_t>(col_index_[static_cast<std::size_t>(x)]);
    const float w = col_weight_[static_cast<std::size_t>(x)];
    out[x] = mixed[u] + w * (mixed[u + 1] - mixed[u]);
  }
}

double Background::at(double x, double y) const {
  const int hs = small_.rows, ws = small_.cols;
  const double u = std::clamp((x + 0.5) / factor_ - 0.5, 0.0, static_cast<double>(ws - 1));
  const double v = std::clamp((y + 0.5) / factor_ - 0.5, 0.0, static_cast<double>(hs - 1));
  const int u0 = std::min(static_cast<int>(u), std::max(0, ws - 2)), u1 = std::min(u0 + 1, ws - 1);
  const int v0 = std::min(static_cast<int>(v), std::max(0, hs - 2)), v1 = std::min(v0 + 1, hs - 1);
  const double wu = u - u0, wv = v - v0;
  const double a =
      small_.at<float>(v0, u0) + wu * (small_.at<float>(v0, u1) - small_.at<float>(v0, u0));
  const double b =
      small_.at<float>(v1, u0) + wu * (small_.at<float>(v1, u1) - small_.at<float>(v1, u0));
  return a + wv * (b - a);
}

namespace {

// Histogram of gray / background over [0, kRatioMax) in kRatioBins bins, every `step`-th pixel in
// both directions, where the background is at least `floor_value`.
constexpr int kRatioBins = 512;
constexpr double kRatioMax = 2.0;

struct RatioHistogram {
  std::vector<double> bins = std::vector<double>(kRatioBins, 0.0);
  double valid = 0, sampled = 0;
};

template <typename T>
void accumulate_ratio(const cv::Mat& gray, const Background& bg, double floor_value, int step,
                      RatioHistogram* h) {
  std::vector<float> brow(static_cast<std::size_t>(gray.cols));
  const double scale = kRatioBins / kRatioMax;
  for (int y = 0; y < gray.rows; y += step) {
    bg.row(y, brow.data());
    const T* gp = gray.ptr<T>(y);
    for (int x = 0; x < gray.cols; x += step) {
      h->sampled += 1;
      const double b = brow[static_cast<std::size_t>(x)];
      if (b < floor_value) continue;
      h->valid += 1;
      const int k =
          std::min(kRatioBins - 1, static_cast<int>(static_cast<double>(gp[x]) / b * scale));
      h->bins[static_cast<std::size_t>(std::max(0, k))] += 1;
    }
  }
}

RatioHistogram ratio_histogram(const cv::Mat& gray, const Background& bg, double floor_value,
                               int step) {
  RatioHistogram h;
  switch (gray.depth()) {
    case CV_8U:
      accumulate_ratio<std::uint8_t>(gray, bg, floor_value, step, &h);
      break;
    case CV_16U:
      accumulate_ratio<std::uint16_t>(gray, bg, floor_value, step, &h);
      break;
    default: {
      cv::Mat f;
      gray.convertTo(f, CV_32F);
      accumulate_ratio<float>(f, bg, floor_value, step, &h);
    }
  }
  return h;
}

// Dark dots put a tail below the background level, bright dots above it: compare the pixels
// more than 25 % darker and brighter than the median ratio (the background dominates the image,
// but bright dots on a dark ground lift the low-passed background, so the median, not 1, is its
// level). Ties, e.g. a blank image, count as dark.
DotPolarity polarity_from(const RatioHistogram& h) {
  double total = 0;
  for (double b : h.bins) total += b;
  double acc = 0, median = 1.0;
  for (int i = 0; i < kRatioBins; ++i) {
    acc += h.bins[static_cast<std::size_t>(i)];
    if (acc >= 0.5 * total) {
      median = (i + 0.5) * kRatioMax / kRatioBins;
      break;
    }
  }
  double dark = 0, bright = 0;
  for (int i = 0; i < kRatioBins; ++i) {
    const double ratio = (i + 0.5) * kRatioMax / kRatioBins;
    if (ratio < 0.75 * median) dark += h.bins[static_cast<std::size_t>(i)];
    if (ratio > 1.25 * median) bright += h.bins[static_cast<std::size_t>(i)];
  }
  return bright > dark ? DotPolarity::kBright : DotPolarity::kDark;
}

// Contrast histogram (256 bins over [0, 1]) from the ratio histogram (bin width 1/256).
std::vector<double> contrast_histogram(const RatioHistogram& h, DotPolarity polarity) {
  constexpr int kHalf = kRatioBins / 2;
  std::vector<double> c(kHalf, 0.0);
  for (int i = 0; i < kRatioBins; ++i) {
    const double n = h.bins[static_cast<std::size_t>(i)];
    int k = 0;
    if (polarity == DotPolarity::kDark) {
      k = i < kHalf ? kHalf - 1 - i : 0;
    } else {
      k = i >= kHalf ? i - kHalf : 0;
    }
    c[static_cast<std::size_t>(k)] += n;
  }
  return c;
}

// Pixel contrast (dots positive) of value g on background b.
inline double contrast_of(double g, double b, DotPolarity polarity) {
  return polarity == DotPolarity::kDark ? 1.0 - g / b : g / b - 1.0;
}

}  // namespace

cv::Mat normalize_background(const cv::Mat& gray, const BackgroundSpec& spec, DotPolarity polarity,
                             double valid_background_fraction, DotPolarity* resolved) {
  const Background bg(gray, spec);
  const double floor_value = std::max(bg.bright() * valid_background_fraction, 1e-12);
  if (polarity == DotPolarity::kAuto)
    polarity = polarity_from(ratio_histogram(gray, bg, floor_value, 4));
  if (resolved) *resolved = polarity;
  cv::Mat image;
  gray.convertTo(image, CV_32F);
  cv::Mat contrast(gray.size(), CV_32F);
  std::vector<float> brow(static_cast<std::size_t>(gray.cols));
  for (int y = 0; y < gray.rows; ++y) {
    bg.row(y, brow.data());
    const float* ip = image.ptr<float>(y);
    float* cp = contrast.ptr<float>(y);
    for (int x = 0; x < gray.cols; ++x) {
      const double b = brow[static_cast<std::size_t>(x)];
      cp[x] = b < floor_value
                  ? 0.0f
                  : static_cast<float>(std::clamp(contrast_of(ip[x], b, polarity), 0.0, 1.0));
    }
  }
  return contrast;
}

double otsu_threshold(const std::vector<double>& histogram, double bin_width) {
  double total = 0, sum_all = 0;
  for (std::size_t b = 0; b < histogram.size(); ++b) {
    total += histogram[b];
    sum_all += static_cast<double>(b) * histogram[b];
  }
  if (total <= 0) return 0.0;
  double w0 = 0, sum0 = 0, best = -1, best_t = 0;
  for (std::size_t b = 0; b + 1 < histogram.size(); ++b) {
    w0 += histogram[b];
    sum0 += static_cast<double>(b) * histogram[b];
    const double w1 = total - w0;
    if (w0 <= 0 || w1 <= 0) continue;
    const double m0 = sum0 / w0, m1 = (sum_all - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      best_t = static_cast<double>(b + 1);
    }
  }
  return best_t * bin_width;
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

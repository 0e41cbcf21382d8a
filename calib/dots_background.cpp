// SPDX-License-Identifier: Apache-2.0
// Background of a dot-target image (closing/opening + low-pass on a reduced copy), the contrast
// of each pixel against it, the polarity of the dots and Otsu's threshold.
#include "calib/dots_background.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <opencv2/imgproc.hpp>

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

}  // namespace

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

}  // namespace

std::string dot_polarity_name(DotPolarity polarity) {
  return enum_name(kDotPolarityNames, polarity);
}

DotPolarity dot_polarity_from_name(const std::string& name) {
  return enum_from_name(kDotPolarityNames, name, "polarity");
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

}  // namespace ldc

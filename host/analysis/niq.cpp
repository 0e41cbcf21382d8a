// SPDX-License-Identifier: Apache-2.0
// NLD/NCD, luma statistics, gamma test images and tone curves (docs/tone.md).
#include "host/analysis/niq.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "host/util/error.h"

namespace ldc {

namespace {

void check_type(const cv::Mat& image, const char* what) {
  const int t = image.type();
  if (image.empty() || (t != CV_8UC1 && t != CV_8UC3 && t != CV_16UC1 && t != CV_16UC3))
    throw Error(std::string(what) + ": expected a non-empty 8/16-bit mono or 3-channel image");
}

int sample(const cv::Mat& image, int row, int col, int ch) {
  if (image.depth() == CV_8U) return image.ptr<std::uint8_t>(row)[col * image.channels() + ch];
  return image.ptr<std::uint16_t>(row)[col * image.channels() + ch];
}

void check_bits(const cv::Mat& image, int bits, const char* what) {
  if (bits < 1 || bits > 16 || (image.depth() == CV_8U && bits > 8))
    throw Error(std::string(what) + ": sample bits " + std::to_string(bits) +
                    " out of range for the image depth",
                Error::kUsage);
  double max_value = 0.0;
  cv::minMaxLoc(image.reshape(1), nullptr, &max_value);
  if (max_value > (1 << bits) - 1)
    throw Error(std::string(what) + ": sample " + std::to_string(static_cast<int>(max_value)) +
                " exceeds the " + std::to_string(bits) + "-bit range");
}

int round_half_up(double v, int max_value) {
  const double r = std::floor(v + 0.5);
  if (r <= 0.0) return 0;
  if (r >= max_value) return max_value;
  return static_cast<int>(r);
}

}  // namespace

cv::Mat luma10(const cv::Mat& image) {
  check_type(image, "luma");
  cv::Mat out(image.rows, image.cols, CV_32SC1);
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c)
      out.at<std::int32_t>(r, c) =
          image.channels() == 1
              ? 10 * sample(image, r, c, 0)
              : 3 * sample(image, r, c, 2) + 6 * sample(image, r, c, 1) + sample(image, r, c, 0);
  return out;
}

cv::Mat luma_image(const cv::Mat& image) {
  const cv::Mat y10 = luma10(image);
  cv::Mat out(image.rows, image.cols, CV_MAKETYPE(image.depth(), 1));
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c) {
      const int y = luma_code(y10.at<std::int32_t>(r, c));
      if (image.depth() == CV_8U)
        out.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(y);
      else
        out.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(y);
    }
  return out;
}

namespace {

// Σ over complete B×B blocks of (max − min) of y10, and the number of blocks. B = 0: global.
std::pair<std::uint64_t, std::uint32_t> block_contrast(const cv::Mat& y10, int block) {
  const int bw = block == 0 ? y10.cols : block, bh = block == 0 ? y10.rows : block;
  std::uint64_t sum = 0;
  std::uint32_t count = 0;
  for (int by = 0; by + bh <= y10.rows; by += bh)
    for (int bx = 0; bx + bw <= y10.cols; bx += bw) {
      int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
      for (int r = by; r < by + bh; ++r)
        for (int c = bx; c < bx + bw; ++c) {
          lo = std::min(lo, y10.at<std::int32_t>(r, c));
          hi = std::max(hi, y10.at<std::int32_t>(r, c));
        }
      sum += static_cast<std::uint64_t>(hi - lo);
      ++count;
    }
  return {sum, count};
}

}  // namespace

LumaStats luma_stats(const cv::Mat& image, int bits) {
  check_type(image, "luma statistics");
  check_bits(image, bits, "luma statistics");
  const cv::Mat y10 = luma10(image);
  LumaStats s;
  s.bits = bits;
  s.pixels = static_cast<std::uint64_t>(image.total());
  s.histogram.assign(std::size_t{1} << bits, 0);
  s.min_luma10 = std::numeric_limits<int>::max();
  s.max_luma10 = 0;
  for (int r = 0; r < y10.rows; ++r)
    for (int c = 0; c < y10.cols; ++c) {
      const int v = y10.at<std::int32_t>(r, c);
      ++s.histogram[static_cast<std::size_t>(luma_code(v))];
      s.sum_luma10 += static_cast<std::uint64_t>(v);
      s.min_luma10 = std::min(s.min_luma10, v);
      s.max_luma10 = std::max(s.max_luma10, v);
    }
  for (std::size_t i = 0; i < kNiqBlockSizes.size(); ++i) {
    const auto bc = block_contrast(y10, kNiqBlockSizes[i]);
    s.block_contrast_sum10[i] = bc.first;
    s.block_count[i] = bc.second;
  }
  return s;
}

double nld(const LumaStats& s) {
  return static_cast<double>(s.sum_luma10) / (10.0 * s.max_code() * static_cast<double>(s.pixels));
}

double ncd(const LumaStats& s, int block) {
  if (block == 0) return (s.max_luma10 - s.min_luma10) / (10.0 * s.max_code());
  for (std::size_t i = 0; i < kNiqBlockSizes.size(); ++i)
    if (kNiqBlockSizes[i] == block) {
      if (s.block_count[i] == 0) return std::numeric_limits<double>::quiet_NaN();
      return static_cast<double>(s.block_contrast_sum10[i]) /
             (10.0 * s.max_code() * s.block_count[i]);
    }
  throw Error("NCD: block size " + std::to_string(block) + " is not one of global, 4, 8, 16",
              Error::kUsage);
}

double ncd_image(const cv::Mat& image, int bits, int block) {
  check_type(image, "NCD");
  check_bits(image, bits, "NCD");
  if (block < 0) throw Error("NCD: block size must be >= 1 or 0 (global)", Error::kUsage);
  const auto bc = block_contrast(luma10(image), block);
  if (bc.second == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(bc.first) / (10.0 * ((1 << bits) - 1) * bc.second);
}

cv::Mat gamma_image(const cv::Mat& image, int bits, double gamma) {
  check_type(image, "gamma image");
  check_bits(image, bits, "gamma image");
  if (!(gamma > 0.0) || !std::isfinite(gamma))
    throw Error("gamma must be a positive number", Error::kUsage);
  const int l = (1 << bits) - 1;
  std::vector<int> table(static_cast<std::size_t>(l) + 1);
  for (int k = 0; k <= l; ++k)
    table[static_cast<std::size_t>(k)] =
        round_half_up(l * std::pow(static_cast<double>(k) / l, gamma), l);
  cv::Mat out = image.clone();
  cv::Mat flat = out.reshape(1);
  for (int r = 0; r < flat.rows; ++r)
    for (int c = 0; c < flat.cols; ++c) {
      if (out.depth() == CV_8U) {
        auto& v = flat.at<std::uint8_t>(r, c);
        v = static_cast<std::uint8_t>(table[v]);
      } else {
        auto& v = flat.at<std::uint16_t>(r, c);
        v = static_cast<std::uint16_t>(table[v]);
      }
    }
  return out;
}

std::vector<NiqRow> niq_table(const cv::Mat& image, int bits, const std::vector<double>& gammas,
                              const std::vector<int>& blocks) {
  const cv::Mat luma = luma_image(image);
  std::vector<NiqRow> rows;
  for (const double g : gammas) {
    const cv::Mat img = gamma_image(luma, bits, g);
    const LumaStats s = luma_stats(img, bits);
    for (const int b : blocks) {
      NiqRow r;
      r.gamma = g;
      r.block = b == 0 ? "global" : std::to_string(b);
      r.nld = nld(s);
      r.ncd = ncd_image(img, bits, b);
      rows.push_back(r);
    }
  }
  return rows;
}

cv::Mat niq_prepare(const cv::Mat& image, int width, int height) {
  check_type(image, "NIQ image");
  if (width <= 0) return luma_image(image);
  cv::Mat resized;
  cv::resize(image, resized, cv::Size(width, height), 0.0, 0.0, cv::INTER_AREA);
  return luma_image(resized);
}

namespace {

void check_curve_bits(int in_bits, int out_bits) {
  if (in_bits < 8 || in_bits > 16 || out_bits < 8 || out_bits > 16)
    throw Error("tone curve: --in-bits and --out-bits must be 8..16", Error::kUsage);
}

// Ratio of output to input gap above which the contrast counts as exaggerated (docs/tone.md).
constexpr double kChoGapGain = 2.0;

}  // namespace

ToneCurve cho_tone_curve(const std::vector<std::uint32_t>& histogram, int in_bits, int out_bits) {
  check_curve_bits(in_bits, out_bits);
  const int li = (1 << in_bits) - 1, lo = (1 << out_bits) - 1;
  if (histogram.size() != static_cast<std::size_t>(li) + 1)
    throw Error("tone curve: the histogram has " + std::to_string(histogram.size()) +
                " bins, expected " + std::to_string(li + 1) + " for " + std::to_string(in_bits) +
                " bits");
  ToneCurve t;
  t.method = "cho";
  t.in_bits = in_bits;
  t.out_bits = out_bits;
  t.table.assign(static_cast<std::size_t>(li) + 1, 0);
  std::uint64_t n = 0;
  int min_level = -1, max_level = -1;
  for (int k = 0; k <= li; ++k)
    if (histogram[static_cast<std::size_t>(k)] != 0) {
      n += histogram[static_cast<std::size_t>(k)];
      if (min_level < 0) min_level = k;
      max_level = k;
    }
  if (n == 0) throw Error("tone curve: the histogram is empty (no pixels)");
  t.min_level = min_level;
  t.max_level = max_level;
  const double scale = static_cast<double>(lo) / li;  // input code -> output code
  if (min_level == max_level) {  // a flat frame: nothing to stretch, the plain rescale
    for (int k = 0; k <= li; ++k)
      t.table[static_cast<std::size_t>(k)] =
          static_cast<std::uint16_t>(round_half_up(k * scale, lo));
    return t;
  }
  // c(k) = cbrt(tan(1.5·P(k))) at the used levels, P the CDF from Min.
  std::vector<int> used;
  std::vector<double> c;
  std::uint64_t cum = 0;
  for (int k = min_level; k <= max_level; ++k) {
    const std::uint32_t h = histogram[static_cast<std::size_t>(k)];
    if (h == 0) continue;
    cum += h;
    used.push_back(k);
    c.push_back(std::cbrt(std::tan(1.5 * static_cast<double>(cum) / static_cast<double>(n))));
  }
  // Display code O(k) = Lo·DR(k)/ln(Lo), DR = Cf·c(k) + ln(LD_min), LD_min = 1. Cf: the largest
  // of 0.1 .. 5.0 whose range O(Max) − O(Min) stays within k1 = Max − Min (in output codes) and
  // whose DR stays within ln(Lo).
  const double k1 = (max_level - min_level) * scale, ln_lo = std::log(static_cast<double>(lo));
  double cf = 0.1;
  for (int i = 1; i <= 50; ++i) {
    const double f = i / 10.0;
    const double range = lo * f * (c.back() - c.front()) / ln_lo;
    if (range > k1 || f * c.back() > ln_lo) break;
    cf = f;
  }
  t.cf = cf;
  // Gap reduction: between consecutive used levels the output step is at most kChoGapGain times
  // the input step; then Min is subtracted (T(Min) = 0); unused levels between used ones are
  // linear between their neighbours, levels below Min give 0 and above Max give T(Max).
  std::vector<double> v(used.size(), 0.0);
  for (std::size_t i = 1; i < used.size(); ++i) {
    const double gap = lo * cf * (c[i] - c[i - 1]) / ln_lo;
    const double limit = kChoGapGain * (used[i] - used[i - 1]) * scale;
    v[i] = v[i - 1] + std::min(gap, limit);
  }
  for (std::size_t i = 0; i + 1 < used.size(); ++i)
    for (int k = used[i]; k < used[i + 1]; ++k) {
      const double w = static_cast<double>(k - used[i]) / (used[i + 1] - used[i]);
      t.table[static_cast<std::size_t>(k)] =
          static_cast<std::uint16_t>(round_half_up(v[i] + w * (v[i + 1] - v[i]), lo));
    }
  for (int k = max_level; k <= li; ++k)
    t.table[static_cast<std::size_t>(k)] = static_cast<std::uint16_t>(round_half_up(v.back(), lo));
  return t;
}

ToneCurve standard_tone_curve(const std::string& method, int in_bits, int out_bits) {
  check_curve_bits(in_bits, out_bits);
  const int li = (1 << in_bits) - 1, lo = (1 << out_bits) - 1;
  ToneCurve t;
  t.method = method;
  t.in_bits = in_bits;
  t.out_bits = out_bits;
  double g = 0.0;
  int kind = 0;
  if (method == "srgb") {
    kind = 1;
  } else if (method == "bt709") {
    kind = 2;
  } else if (method.rfind("gamma:", 0) == 0) {
    const std::string num = method.substr(6);
    std::size_t used = 0;
    try {
      g = std::stod(num, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != num.size() || !(g > 0.0) || !std::isfinite(g))
      throw Error("tone method '" + method + "': G must be a positive number", Error::kUsage);
  } else {
    throw Error("tone method '" + method + "' is not one of cho, gamma:G, srgb, bt709",
                Error::kUsage);
  }
  t.table.resize(static_cast<std::size_t>(li) + 1);
  for (int k = 0; k <= li; ++k) {
    const double x = static_cast<double>(k) / li;
    double y = 0.0;
    if (kind == 0)
      y = std::pow(x, g);
    else if (kind == 1)
      y = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
    else
      y = x < 0.018 ? 4.5 * x : 1.099 * std::pow(x, 0.45) - 0.099;
    t.table[static_cast<std::size_t>(k)] = static_cast<std::uint16_t>(round_half_up(lo * y, lo));
  }
  return t;
}

cv::Mat apply_tone_curve(const cv::Mat& image, const ToneCurve& curve) {
  check_type(image, "apply tone curve");
  check_bits(image, curve.in_bits, "apply tone curve");
  const int depth = curve.out_bits <= 8 ? CV_8U : CV_16U;
  cv::Mat out(image.rows, image.cols, CV_MAKETYPE(depth, image.channels()));
  const cv::Mat src = image.reshape(1);
  cv::Mat dst = out.reshape(1);
  for (int r = 0; r < src.rows; ++r)
    for (int c = 0; c < src.cols; ++c) {
      const int k = src.depth() == CV_8U ? src.at<std::uint8_t>(r, c) : src.at<std::uint16_t>(r, c);
      const std::uint16_t v = curve.table[static_cast<std::size_t>(k)];
      if (depth == CV_8U)
        dst.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(v);
      else
        dst.at<std::uint16_t>(r, c) = v;
    }
  return out;
}

}  // namespace ldc

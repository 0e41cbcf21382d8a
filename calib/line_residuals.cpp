// SPDX-License-Identifier: Apache-2.0
// Straightness residuals of grouped lines (how far each point is from its line's straight fit),
// and their JSON form shared by the dots and lines calibration reports.
#include "calib/line_residuals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ldc {
namespace {

nlohmann::json family_json(const FamilyResiduals& f, bool detail) {
  nlohmann::json j = {
      {"count", f.all.count}, {"max", f.all.max}, {"mean", f.all.mean}, {"rms", f.all.rms}};
  if (detail) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& l : f.lines) {
      lines.push_back({{"index", l.index},
                       {"count", l.stats.count},
                       {"max", l.stats.max},
                       {"mean", l.stats.mean},
                       {"rms", l.stats.rms}});
    }
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : f.points) pts.push_back({p.radius, p.residual});
    j["lines"] = std::move(lines);
    j["radius_residual"] = std::move(pts);
  }
  return j;
}

}  // namespace

Residuals straightness_residuals(const GroupedLines& lines, const cv::Point2d& center) {
  Residuals out;
  for (bool h : {true, false}) {
    const auto& fam = h ? lines.horizontal : lines.vertical;
    FamilyResiduals& fr = h ? out.horizontal : out.vertical;
    double sum = 0, sum2 = 0;
    for (const auto& line : fam) {
      const auto& pts = line.points;
      if (pts.size() < 2) continue;
      double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
      for (const auto& q : pts) {
        const cv::Point2d v = q - center;
        const double t = line_run(v, h), a = line_across(v, h);
        n += 1;
        st += t;
        sv += a;
        stt += t * t;
        stv += t * a;
      }
      const double dxx = stt - st * st / n;
      const double m = dxx > 0 ? (stv - st * sv / n) / dxx : 0.0;
      const double c = (sv - m * st) / n;
      const double norm = std::hypot(1.0, m);
      LineResidual lr;
      lr.index = line.index;
      double lsum = 0, lsum2 = 0;
      for (const auto& q : pts) {
        const cv::Point2d v = q - center;
        const double r = std::abs(line_across(v, h) - m * line_run(v, h) - c) / norm;
        fr.points.push_back({std::hypot(v.x, v.y), r});
        lr.stats.max = std::max(lr.stats.max, r);
        lsum += r;
        lsum2 += r * r;
      }
      lr.stats.count = static_cast<int>(pts.size());
      lr.stats.mean = lsum / n;
      lr.stats.rms = std::sqrt(lsum2 / n);
      fr.all.max = std::max(fr.all.max, lr.stats.max);
      fr.all.count += lr.stats.count;
      sum += lsum;
      sum2 += lsum2;
      fr.lines.push_back(lr);
    }
    if (fr.all.count > 0) {
      fr.all.mean = sum / fr.all.count;
      fr.all.rms = std::sqrt(sum2 / fr.all.count);
    }
  }
  return out;
}

nlohmann::json residuals_json(const Residuals& r, bool detail) {
  return {{"horizontal", family_json(r.horizontal, detail)},
          {"vertical", family_json(r.vertical, detail)}};
}

std::string describe_residuals(const Residuals& r, const char* unit, int digits) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "horizontal max %.3f mean %.*f rms %.*f px (%d %s) | vertical max %.3f mean %.*f "
                "rms %.*f px (%d %s)",
                r.horizontal.all.max, digits, r.horizontal.all.mean, digits, r.horizontal.all.rms,
                r.horizontal.all.count, unit, r.vertical.all.max, digits, r.vertical.all.mean,
                digits, r.vertical.all.rms, r.vertical.all.count, unit);
  return buf;
}

}  // namespace ldc

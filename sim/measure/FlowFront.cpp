#include "sim/measure/FlowFront.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace sccmix::sim {

SpreadMeasure measureSpread(const Particles& P, const FrontSettings& s) {
  std::vector<double> r[4];
  const double tanHalf = std::tan(s.sector_half_angle_deg * M_PI / 180.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3& x = P.x[i];
    if (x.z() > s.max_height_m) continue;
    const double ax = std::abs(x.x()), ay = std::abs(x.y());
    const double rr = std::hypot(x.x(), x.y());
    if (ay <= tanHalf * ax) r[x.x() >= 0 ? 0 : 1].push_back(rr);
    if (ax <= tanHalf * ay) r[x.y() >= 0 ? 2 : 3].push_back(rr);
  }
  double R[4];
  for (int k = 0; k < 4; ++k) {
    auto& v = r[k];
    if (v.empty()) {
      R[k] = 0;
      continue;
    }
    const std::size_t rank = std::min(v.size(), static_cast<std::size_t>(std::max(1, s.rank)));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(rank - 1), v.end(),
                     std::greater<double>());
    R[k] = v[rank - 1] + s.edge_m;
  }
  SpreadMeasure m;
  m.diameter_x_m = R[0] + R[1];
  m.diameter_y_m = R[2] + R[3];
  m.spread_m = 0.5 * (m.diameter_x_m + m.diameter_y_m);
  return m;
}

std::vector<HeightProfilePoint> heightProfile(const Particles& P, double bin_m, double edge_m) {
  double rmax = 0;
  for (const Vec3& x : P.x) rmax = std::max(rmax, std::hypot(x.x(), x.y()));
  const std::size_t nb = static_cast<std::size_t>(rmax / bin_m) + 1;
  std::vector<std::vector<double>> z(nb);
  for (const Vec3& x : P.x)
    z[static_cast<std::size_t>(std::hypot(x.x(), x.y()) / bin_m)].push_back(x.z());
  std::vector<HeightProfilePoint> out;
  for (std::size_t b = 0; b < nb; ++b) {
    auto& v = z[b];
    double h = 0;
    if (!v.empty()) {
      const std::size_t rank = std::min<std::size_t>(3, v.size());
      std::nth_element(v.begin(), v.begin() + static_cast<long>(rank - 1), v.end(),
                       std::greater<double>());
      h = v[rank - 1] + edge_m;
    }
    out.push_back({(static_cast<double>(b) + 0.5) * bin_m, h});
  }
  return out;
}

double surfaceHeightAt(const Particles& P, double x, double y, double radius_m, double edge_m) {
  double top[3] = {-1e300, -1e300, -1e300};
  int count = 0;
  for (const Vec3& p : P.x) {
    if ((p.x() - x) * (p.x() - x) + (p.y() - y) * (p.y() - y) > radius_m * radius_m) continue;
    ++count;
    double z = p.z();
    for (double& t : top)
      if (z > t) std::swap(z, t);
  }
  if (count == 0) return 0.0;
  return top[std::min(count, 3) - 1] + edge_m;
}

double columnHeightAt(const Particles& P, double x, double y, double radius_m, double edge_m,
                      double gap_m) {
  std::vector<double> zs;
  for (const Vec3& p : P.x)
    if ((p.x() - x) * (p.x() - x) + (p.y() - y) * (p.y() - y) <= radius_m * radius_m)
      zs.push_back(p.z());
  std::sort(zs.begin(), zs.end());
  double top = 0.0;
  bool any = false;
  for (double z : zs) {
    if (z - top > gap_m) break;
    top = std::max(top, z);
    any = true;
  }
  return any ? top + edge_m : 0.0;
}

double meanDepthIn(const Particles& P, double x0, double x1, double y0, double y1, double gap_m) {
  const double area = (x1 - x0) * (y1 - y0);
  if (!(area > 0) || !(P.volume_m3 > 0)) return 0.0;
  // each particle stands for a cube of side r0 around it: it counts with the share of that
  // cube's footprint inside the rectangle (so a lattice gives its depth for any rectangle)
  const double r0 = std::cbrt(P.volume_m3), half = 0.5 * r0;
  auto share = [&](double c, double lo, double hi) {
    return std::max(0.0, std::min(c + half, hi) - std::max(c - half, lo)) / r0;
  };
  std::vector<std::pair<double, double>> zw;  // (z, footprint share)
  for (const Vec3& p : P.x) {
    const double w = share(p.x(), x0, x1) * share(p.y(), y0, y1);
    if (w > 0) zw.emplace_back(p.z(), w);
  }
  std::sort(zw.begin(), zw.end());
  double top = 0.0, standing = 0.0;
  for (const auto& [z, w] : zw) {
    if (z - top > gap_m) break;
    top = std::max(top, z);
    standing += w;
  }
  return standing * P.volume_m3 / area;
}

std::optional<double> firstCrossing(const std::vector<TimeValue>& s, double level) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i].value >= level) {
      if (i == 0) return s[0].time_s;
      const double f = (level - s[i - 1].value) / (s[i].value - s[i - 1].value);
      return s[i - 1].time_s + f * (s[i].time_s - s[i - 1].time_s);
    }
  }
  return std::nullopt;
}

std::optional<double> trailingSlope(const std::vector<TimeValue>& s, std::size_t end,
                                    double window_s) {
  if (end >= s.size()) return std::nullopt;
  const double tEnd = s[end].time_s;
  std::size_t begin = end;
  while (begin > 0 && s[begin - 1].time_s > tEnd - window_s) --begin;
  if (begin == 0) return std::nullopt;  // the series does not reach back a whole window
  --begin;                              // the sample at (or just before) the window's start
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  for (std::size_t k = begin; k <= end; ++k) {
    const double t = s[k].time_s - tEnd, v = s[k].value;
    n += 1;
    st += t;
    sv += v;
    stt += t * t;
    stv += t * v;
  }
  const double den = n * stt - st * st;
  if (n < 3 || !(den > 0)) return std::nullopt;
  return (n * stv - st * sv) / den;
}

bool stoppedAt(const std::vector<TimeValue>& s, std::size_t end, double speed_m_s, double window_s,
               double after_s) {
  if (end >= s.size() || s[end].time_s < after_s + window_s) return false;
  const auto slope = trailingSlope(s, end, window_s);
  return slope && 0.5 * *slope < speed_m_s;
}

std::optional<double> stopTime(const std::vector<TimeValue>& s, double speed_m_s, double window_s,
                               double after_s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (stoppedAt(s, i, speed_m_s, window_s, after_s)) return s[i].time_s;
  return std::nullopt;
}

}  // namespace sccmix::sim

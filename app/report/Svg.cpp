#include "report/Svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

namespace sccmix::app::report {

namespace {

// Layout, in SVG user units (px at 96 dpi).
constexpr double kLeft = 64, kRight = 18, kTitleH = 22, kLegendH = 18, kBottom = 44;
constexpr double kFontPx = 11;

bool finite(double v) {
  return std::isfinite(v);
}

/// Maps data to pixels on one axis.
struct Scale {
  Axis axis;
  double p0, p1;  ///< pixel positions of axis.min and axis.max
  double t(double v) const { return axis.log ? std::log10(std::max(v, 1e-300)) : v; }
  double operator()(double v) const {
    const double a = t(axis.min), b = t(axis.max);
    return b > a ? p0 + (t(v) - a) / (b - a) * (p1 - p0) : p0;
  }
};

std::vector<double> logTicks(double lo, double hi) {
  std::vector<double> out;
  const int e0 = static_cast<int>(std::floor(std::log10(lo))),
            e1 = static_cast<int>(std::ceil(std::log10(hi)));
  const bool fine = e1 - e0 <= 2;
  for (int e = e0; e <= e1; ++e)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = m * std::pow(10.0, e);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push_back(v);
    }
  return out;
}

std::vector<double> ticksOf(const Axis& a) {
  if (!a.ticks.empty()) return a.ticks;
  return a.log ? logTicks(a.min, a.max) : niceTicks(a.min, a.max);
}

std::string svgOpen(const std::string& id, const std::string& title, double w, double h) {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" data-chart=\"" << esc(id)
    << "\" width=\"" << num(w, 0) << "\" height=\"" << num(h, 0) << "\" viewBox=\"0 0 " << num(w, 0)
    << " " << num(h, 0) << "\" font-family=\"sans-serif\" font-size=\"" << num(kFontPx, 0)
    << "\" role=\"img\"><title>" << esc(title) << "</title>"
    << "<rect x=\"0\" y=\"0\" width=\"" << num(w, 0) << "\" height=\"" << num(h, 0)
    << "\" fill=\"#ffffff\"/>"
    << "<text x=\"" << num(w / 2, 1) << "\" y=\"15\" text-anchor=\"middle\" font-size=\"13\" "
    << "font-weight=\"bold\">" << esc(title) << "</text>";
  return s.str();
}

/// Frame, grid, ticks and axis labels of a plot area.
std::string axes(const Scale& sx, const Scale& sy, bool x_ticks = true) {
  std::ostringstream s;
  const double x0 = sx.p0, x1 = sx.p1, y0 = sy.p0, y1 = sy.p1;  // y0 bottom, y1 top
  s << "<g class=\"axes\" stroke=\"#cccccc\" stroke-width=\"0.5\">";
  for (double t : ticksOf(sy.axis))
    s << "<line x1=\"" << num(x0) << "\" x2=\"" << num(x1) << "\" y1=\"" << num(sy(t)) << "\" y2=\""
      << num(sy(t)) << "\"/>";
  if (x_ticks)
    for (double t : ticksOf(sx.axis))
      s << "<line y1=\"" << num(y0) << "\" y2=\"" << num(y1) << "\" x1=\"" << num(sx(t))
        << "\" x2=\"" << num(sx(t)) << "\"/>";
  s << "</g><rect x=\"" << num(x0) << "\" y=\"" << num(y1) << "\" width=\"" << num(x1 - x0)
    << "\" height=\"" << num(y0 - y1) << "\" fill=\"none\" stroke=\"#333333\"/>";
  s << "<g class=\"ticks\" fill=\"#333333\">";
  for (double t : ticksOf(sy.axis))
    s << "<text x=\"" << num(x0 - 4) << "\" y=\"" << num(sy(t) + 4) << "\" text-anchor=\"end\">"
      << tickLabel(t) << "</text>";
  if (x_ticks)
    for (double t : ticksOf(sx.axis))
      s << "<text x=\"" << num(sx(t)) << "\" y=\"" << num(y0 + 14) << "\" text-anchor=\"middle\">"
        << tickLabel(t) << "</text>";
  s << "</g>";
  s << "<text class=\"xlabel\" x=\"" << num((x0 + x1) / 2) << "\" y=\"" << num(y0 + 32)
    << "\" text-anchor=\"middle\">" << esc(sx.axis.label) << "</text>";
  s << "<text class=\"ylabel\" transform=\"translate(14," << num((y0 + y1) / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">" << esc(sy.axis.label) << "</text>";
  return s.str();
}

std::string legend(const std::vector<std::pair<std::string, std::string>>& items, double x,
                   double y, double width) {
  std::ostringstream s;
  s << "<g class=\"legend\">";
  double cx = x, cy = y;
  for (const auto& [name, colour] : items) {
    const double w = 18 + 6.2 * static_cast<double>(name.size()) + 14;
    if (cx + w > x + width && cx > x) {
      cx = x;
      cy += kLegendH;
    }
    s << "<rect x=\"" << num(cx) << "\" y=\"" << num(cy - 9) << "\" width=\"12\" height=\"10\" "
      << "fill=\"" << colour << "\"/><text x=\"" << num(cx + 16) << "\" y=\"" << num(cy) << "\">"
      << esc(name) << "</text>";
    cx += w;
  }
  s << "</g>";
  return s.str();
}

/// Rows the legend takes at this width.
int legendRows(const std::vector<std::string>& names, double width) {
  if (names.empty()) return 0;
  int rows = 1;
  double cx = 0;
  for (const auto& n : names) {
    const double w = 18 + 6.2 * static_cast<double>(n.size()) + 14;
    if (cx + w > width && cx > 0) {
      ++rows;
      cx = 0;
    }
    cx += w;
  }
  return rows;
}

std::string seriesSvg(const Series& se, const Scale& sx, const Scale& sy) {
  std::ostringstream s;
  s << "<g class=\"series\" data-series=\"" << esc(se.name) << "\">";
  const size_t n = std::min(se.x.size(), se.y.size());
  auto errorBar = [&](double xa, double ya, double xb, double yb) {
    s << "<line x1=\"" << num(sx(xa)) << "\" y1=\"" << num(sy(ya)) << "\" x2=\"" << num(sx(xb))
      << "\" y2=\"" << num(sy(yb)) << "\" stroke=\"" << se.colour << "\" stroke-width=\"1.2\"/>";
  };
  for (size_t i = 0; i < n; ++i) {
    if (!finite(se.x[i]) || !finite(se.y[i])) continue;
    if (i < se.y_lo.size() && i < se.y_hi.size())
      errorBar(se.x[i], se.y_lo[i], se.x[i], se.y_hi[i]);
    if (i < se.x_lo.size() && i < se.x_hi.size())
      errorBar(se.x_lo[i], se.y[i], se.x_hi[i], se.y[i]);
  }
  if (se.line && n > 1) {
    s << "<polyline fill=\"none\" stroke=\"" << se.colour << "\" stroke-width=\"1.6\""
      << (se.dash.empty() ? "" : " stroke-dasharray=\"" + se.dash + "\"") << " points=\"";
    for (size_t i = 0; i < n; ++i)
      if (finite(se.x[i]) && finite(se.y[i]))
        s << num(sx(se.x[i])) << "," << num(sy(se.y[i])) << " ";
    s << "\"/>";
  }
  if (se.markers)
    for (size_t i = 0; i < n; ++i)
      if (finite(se.x[i]) && finite(se.y[i]))
        s << "<circle cx=\"" << num(sx(se.x[i])) << "\" cy=\"" << num(sy(se.y[i])) << "\" r=\""
          << num(se.marker_radius) << "\" fill=\"" << se.colour << "\" stroke=\"#ffffff\" "
          << "stroke-width=\"0.6\"/>";
  s << "</g>";
  return s.str();
}

/// A sequential colour scale (viridis-like), t in [0, 1].
std::string sequential(double t) {
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(std::lround(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]))),
                static_cast<int>(std::lround(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]))),
                static_cast<int>(std::lround(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]))));
  return buf;
}

}  // namespace

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&#39;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string num(double v, int digits) {
  if (!finite(v)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {  // no "-0.0"
    bool zero = true;
    for (char c : s.substr(1))
      if (c != '0' && c != '.') zero = false;
    if (zero) s = s.substr(1);
  }
  return s;
}

std::string tickLabel(double v) {
  if (std::abs(v) < 1e-12) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

std::string paletteColour(size_t i) {
  static const char* p[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                            "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return p[i % 10];
}

std::string constituentColour(const std::string& name, size_t fallback) {
  static const std::map<std::string, std::string> known = {{"cement", "#7f7f7f"},
                                                           {"micro_silica", "#4b4b8f"},
                                                           {"ggbs", "#c7c7c7"},
                                                           {"fly_ash", "#8c564b"},
                                                           {"limestone_powder", "#e8d8a8"},
                                                           {"sand", "#e0a040"},
                                                           {"quartz_sand", "#f0c070"},
                                                           {"coarse_aggregate", "#a0522d"},
                                                           {"water", "#4a90d9"},
                                                           {"superplasticiser", "#2ca02c"},
                                                           {"vma", "#98df8a"},
                                                           {"steel_fibres", "#333333"},
                                                           {"air", "#f4f4ff"}};
  for (const auto& [k, c] : known)
    if (name == k || name.rfind(k + "_", 0) == 0) return c;
  return paletteColour(fallback);
}

Axis axisFor(const std::string& label, const std::vector<double>& values, bool include_zero) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values)
    if (finite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!finite(lo)) lo = 0, hi = 1;
  if (include_zero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  if (!(hi > lo)) {
    const double d = std::abs(hi) > 0 ? 0.1 * std::abs(hi) : 1.0;
    lo -= d;
    hi += d;
  }
  const std::vector<double> t = niceTicks(lo, hi);
  const double step = t.size() > 1 ? t[1] - t[0] : (hi - lo);
  Axis a;
  a.label = label;
  a.min = std::floor(lo / step + 1e-9) * step;
  a.max = std::ceil(hi / step - 1e-9) * step;
  return a;
}

std::string renderXY(const XYChart& c) {
  std::vector<std::string> names;
  std::vector<std::pair<std::string, std::string>> items;
  for (const auto& s : c.series)
    if (!s.name.empty()) {
      names.push_back(s.name);
      items.push_back({s.name, s.colour});
    }
  const double top = kTitleH + kLegendH * legendRows(names, c.width - kLeft - kRight) + 8;
  const Scale sx{c.x, kLeft, c.width - kRight};
  const Scale sy{c.y, c.height - kBottom, top};
  std::ostringstream s;
  s << svgOpen(c.id, c.title, c.width, c.height);
  s << legend(items, kLeft, kTitleH + 12, c.width - kLeft - kRight);
  s << axes(sx, sy);
  s << "<clipPath id=\"clip-" << esc(c.id) << "\"><rect x=\"" << num(sx.p0) << "\" y=\""
    << num(sy.p1) << "\" width=\"" << num(sx.p1 - sx.p0) << "\" height=\"" << num(sy.p0 - sy.p1)
    << "\"/></clipPath><g clip-path=\"url(#clip-" << esc(c.id) << ")\">";
  for (const auto& b : c.bands) {
    const double x0 = sx(b.x0), x1 = sx(b.x1), y0 = sy(b.y0), y1 = sy(b.y1);
    s << "<rect class=\"band\" x=\"" << num(std::min(x0, x1)) << "\" y=\"" << num(std::min(y0, y1))
      << "\" width=\"" << num(std::abs(x1 - x0)) << "\" height=\"" << num(std::abs(y1 - y0))
      << "\" fill=\"" << b.colour << "\" fill-opacity=\"" << num(b.opacity, 2) << "\"/>";
  }
  for (const auto& se : c.series) s << seriesSvg(se, sx, sy);
  s << "</g>";
  for (const auto& m : c.markers) {
    if (!(m.x >= c.x.min && m.x <= c.x.max)) continue;
    s << "<line class=\"marker\" x1=\"" << num(sx(m.x)) << "\" x2=\"" << num(sx(m.x)) << "\" y1=\""
      << num(sy.p0) << "\" y2=\"" << num(sy.p1) << "\" stroke=\"" << m.colour
      << "\" stroke-dasharray=\"3 3\"/><text x=\"" << num(sx(m.x) + 3) << "\" y=\""
      << num(sy.p1 + 12) << "\" fill=\"" << m.colour << "\">" << esc(m.label) << "</text>";
  }
  s << "</svg>";
  return s.str();
}

std::string renderBars(const BarChart& c) {
  std::vector<std::string> names;
  std::vector<std::pair<std::string, std::string>> items;
  for (size_t k = 0; k < c.series.size(); ++k) {
    names.push_back(c.series[k].first);
    items.push_back({c.series[k].first, paletteColour(k)});
  }
  if (c.series.size() < 2) items.clear(), names.clear();
  const double top = kTitleH + kLegendH * legendRows(names, c.width - kLeft - kRight) + 8;
  Axis xa;
  xa.min = 0;
  xa.max = static_cast<double>(std::max<size_t>(1, c.categories.size()));
  const Scale sx{xa, kLeft, c.width - kRight};
  const Scale sy{c.y, c.height - kBottom - 12, top};
  std::ostringstream s;
  s << svgOpen(c.id, c.title, c.width, c.height);
  s << legend(items, kLeft, kTitleH + 12, c.width - kLeft - kRight);
  s << axes(sx, sy, false);
  const double group = (sx.p1 - sx.p0) / xa.max;
  const double bw = 0.8 * group / static_cast<double>(std::max<size_t>(1, c.series.size()));
  for (size_t i = 0; i < c.categories.size(); ++i) {
    const double gx = sx.p0 + (static_cast<double>(i) + 0.1) * group;
    for (size_t k = 0; k < c.series.size(); ++k) {
      const double v = i < c.series[k].second.size() ? c.series[k].second[i] : NAN;
      if (!finite(v)) continue;
      const double y = sy(std::clamp(v, c.y.min, c.y.max));
      s << "<rect class=\"bar\" x=\"" << num(gx + static_cast<double>(k) * bw) << "\" y=\""
        << num(y) << "\" width=\"" << num(bw * 0.92) << "\" height=\"" << num(sy.p0 - y)
        << "\" fill=\"" << paletteColour(k) << "\"><title>" << esc(c.categories[i]) << ": "
        << tickLabel(v) << "</title></rect>";
    }
    s << "<text x=\"" << num(gx + 0.4 * group) << "\" y=\"" << num(sy.p0 + 14)
      << "\" text-anchor=\"middle\">" << esc(c.categories[i]) << "</text>";
  }
  s << "</svg>";
  return s.str();
}

std::string renderStackedBars(const StackedBars& c) {
  std::vector<std::string> names;
  for (const auto& [label, parts] : c.rows)
    for (const auto& [name, v] : parts)
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  std::vector<std::pair<std::string, std::string>> items;
  for (size_t i = 0; i < names.size(); ++i)
    items.push_back({names[i], constituentColour(names[i], i)});
  constexpr double kLabelW = 110, kRowH = 22;
  const double plotTop = kTitleH + 8;
  const double plotBottom = plotTop + kRowH * static_cast<double>(c.rows.size());
  const double height = plotBottom + 40 + kLegendH * legendRows(names, c.width - kLabelW - kRight);
  const Scale sx{c.x, kLabelW, c.width - kRight};
  std::ostringstream s;
  s << svgOpen(c.id, c.title, c.width, height);
  for (size_t r = 0; r < c.rows.size(); ++r) {
    const double y = plotTop + kRowH * static_cast<double>(r);
    s << "<text x=\"" << num(kLabelW - 6) << "\" y=\"" << num(y + 15) << "\" text-anchor=\"end\">"
      << esc(c.rows[r].first) << "</text>";
    double acc = 0;
    for (const auto& [name, v] : c.rows[r].second) {
      if (!(v > 0)) continue;
      const size_t k =
          static_cast<size_t>(std::find(names.begin(), names.end(), name) - names.begin());
      s << "<rect class=\"part\" x=\"" << num(sx(acc)) << "\" y=\"" << num(y + 3) << "\" width=\""
        << num(sx(acc + v) - sx(acc)) << "\" height=\"" << num(kRowH - 6) << "\" fill=\""
        << constituentColour(name, k) << "\" stroke=\"#ffffff\" stroke-width=\"0.5\"><title>"
        << esc(name) << ": " << num(v, 2) << "</title></rect>";
      acc += v;
    }
  }
  s << "<g class=\"ticks\" fill=\"#333333\">";
  for (double t : niceTicks(c.x.min, c.x.max))
    s << "<line x1=\"" << num(sx(t)) << "\" x2=\"" << num(sx(t)) << "\" y1=\"" << num(plotBottom)
      << "\" y2=\"" << num(plotBottom + 4) << "\" stroke=\"#333333\"/><text x=\"" << num(sx(t))
      << "\" y=\"" << num(plotBottom + 15) << "\" text-anchor=\"middle\">" << tickLabel(t)
      << "</text>";
  s << "</g><text class=\"xlabel\" x=\"" << num((sx.p0 + sx.p1) / 2) << "\" y=\""
    << num(plotBottom + 30) << "\" text-anchor=\"middle\">" << esc(c.x.label) << "</text>";
  s << legend(items, kLabelW, plotBottom + 48, c.width - kLabelW - kRight);
  s << "</svg>";
  return s.str();
}

std::string renderPointCloud(const PointCloud& c) {
  const double plotW = c.width - kLeft - kRight - 70;  // 70: the colour legend
  const double ra = c.ha.max - c.ha.min, rb = c.va.max - c.va.min;
  const double k = std::min(plotW / std::max(ra, 1e-12), c.max_height / std::max(rb, 1e-12));
  const double w = ra * k;
  // Flat views: stretch the vertical coordinate (a whole factor, at most max_exaggeration).
  const double stretch =
      std::clamp(std::ceil(c.min_height / std::max(rb * k, 1e-12)), 1.0, c.max_exaggeration);
  const double h = rb * k * stretch;
  const std::string title =
      stretch > 1 ? c.title + " (vertical scale x" + num(stretch, 0) + ")" : c.title;
  const double top = kTitleH + 10, height = top + h + kBottom;
  const Scale sx{c.ha, kLeft, kLeft + w};
  const Scale sy{c.va, top + h, top};
  double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
  for (double v : c.value) vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  if (!(vmax > vmin)) vmin = 0, vmax = std::max(1e-9, vmax);
  std::ostringstream s;
  s << svgOpen(c.id, title, c.width, height);
  s << axes(sx, sy);
  s << "<g class=\"points\">";
  for (size_t i = 0; i < std::min(c.a.size(), c.b.size()); ++i)
    s << "<circle cx=\"" << num(sx(c.a[i])) << "\" cy=\"" << num(sy(c.b[i]))
      << "\" r=\"1.4\" fill=\""
      << sequential(i < c.value.size() ? (c.value[i] - vmin) / (vmax - vmin) : 0) << "\"/>";
  s << "</g>";
  // Colour legend: five steps from vmin to vmax.
  const double lx = kLeft + w + 24;
  s << "<g class=\"colour-legend\"><text x=\"" << num(lx) << "\" y=\"" << num(top - 2) << "\">"
    << esc(c.value_label) << "</text>";
  for (int i = 0; i < 5; ++i) {
    const double t = i / 4.0;
    s << "<rect x=\"" << num(lx) << "\" y=\"" << num(top + 6 + 18 * (4 - i)) << "\" width=\"14\" "
      << "height=\"16\" fill=\"" << sequential(t) << "\"/><text x=\"" << num(lx + 18) << "\" y=\""
      << num(top + 18 + 18 * (4 - i)) << "\">" << num(vmin + t * (vmax - vmin), 3) << "</text>";
  }
  s << "</g></svg>";
  return s.str();
}

}  // namespace sccmix::app::report

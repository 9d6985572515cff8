#pragma once
// Inline SVG charts for the HTML reports (ReportCommand.h): plain functions of
// the figures, no state. Every chart is one <svg class="chart"
// data-chart="ID"> element, well-formed XML (XHTML-compatible), with axes
// that carry their units, a legend where there is more than one series, and
// fixed number formatting, so that the same figures give the same bytes.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sccmix::app::report {

/// XML text escaping (&, <, >, ", ').
std::string esc(const std::string& s);
/// Fixed-point number, trailing zeros kept ("12.50").
std::string num(double v, int digits = 1);
/// Up to `digits` significant digits, no trailing zeros (for tick labels).
std::string tickLabel(double v);
/// "Nice" tick values covering [lo, hi] (about `target` of them).
std::vector<double> niceTicks(double lo, double hi, int target = 6);
/// A colour of the report's palette, by index (cycles).
std::string paletteColour(size_t i);
/// A stable colour per constituent name (known materials get their own).
std::string constituentColour(const std::string& name, size_t fallback_index);

struct Axis {
  std::string label;  ///< with its unit, e.g. "time (s)"
  double min = 0, max = 1;
  bool log = false;
  std::vector<double> ticks;  ///< explicit ticks; empty: nice ones
};

/// An axis that covers `values` (and 0 if include_zero), widened to nice ticks.
Axis axisFor(const std::string& label, const std::vector<double>& values, bool include_zero);

struct Series {
  std::string name;
  std::string colour;
  std::vector<double> x, y;
  bool line = true;
  bool markers = false;
  double marker_radius = 3;
  std::string dash;  ///< stroke-dasharray, e.g. "4 3"
  /// Error bars (each empty or as long as x): x and y intervals.
  std::vector<double> x_lo, x_hi, y_lo, y_hi;
};

/// A vertical line at x with a label (e.g. t500 or a class limit).
struct Marker {
  double x = 0;
  std::string label;
  std::string colour = "#555555";
};

/// A shaded rectangle in data coordinates (e.g. an uncertainty band).
struct Band {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  std::string colour = "#1f77b4";
  double opacity = 0.15;
};

struct XYChart {
  std::string id;  ///< data-chart
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  std::vector<Marker> markers;
  std::vector<Band> bands;
  double width = 680, height = 300;
};

std::string renderXY(const XYChart& chart);

/// Grouped vertical bars: one group per category, one bar per series.
struct BarChart {
  std::string id, title;
  std::vector<std::string> categories;
  std::vector<std::pair<std::string, std::vector<double>>> series;  ///< name, value per category
  Axis y;
  double width = 680, height = 300;
};

std::string renderBars(const BarChart& chart);

/// Horizontal stacked bars (e.g. composition by volume): one row per item,
/// parts in the order given, widths in the unit of `x` (e.g. % of 1 m3).
struct StackedBars {
  std::string id, title;
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> rows;
  Axis x;
  double width = 680;
};

std::string renderStackedBars(const StackedBars& chart);

/// A scatter of many points in two coordinates at equal scale (a view of the
/// particles), coloured by `value` on a sequential scale with its legend.
struct PointCloud {
  std::string id, title;
  std::vector<double> a, b, value;  ///< horizontal, vertical coordinate, colour value
  Axis ha, va;                      ///< the view's extent; scaled equally
  std::string value_label;          ///< e.g. "speed (m/s)"
  double width = 680;
  double max_height = 420;
  /// The vertical coordinate is stretched up to this factor where the view would be
  /// flatter than min_height (e.g. a slump heap seen from the side); the title says so.
  double max_exaggeration = 1;
  double min_height = 90;
};

std::string renderPointCloud(const PointCloud& cloud);

}  // namespace sccmix::app::report

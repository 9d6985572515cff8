// The report's design header and simulation-run sections (ReportSections.h).
#include <algorithm>
#include <cmath>

#include "TextTable.h"
#include "core/Errors.h"
#include "report/ReportSections.h"
#include "report/Svg.h"

namespace sccmix::app::report {

using nlohmann::json;

namespace {

/// Bins of the L-box's surface profile along the box, mm.
constexpr double kProfileBinMm = 10.0;
/// The surface of a bin: this quantile of its particles' heights (robust to drops).
constexpr double kSurfaceQuantile = 0.95;

std::vector<double> numbers(const json& j, const char* key) {
  std::vector<double> v;
  if (!j.contains(key) || !j.at(key).is_array()) return v;
  for (const auto& x : j.at(key)) v.push_back(x.is_number() ? x.get<double>() : NAN);
  return v;
}

std::string figure(const json& j, const char* key, int digits, const std::string& unit) {
  if (!j.contains(key) || j.at(key).is_null()) return "-";
  if (j.at(key).is_number()) return fixed(j.at(key).get<double>(), digits) + unit;
  if (j.at(key).is_boolean()) return j.at(key).get<bool>() ? "yes" : "no";
  return j.at(key).is_string() ? j.at(key).get<std::string>() : j.at(key).dump();
}

void timeChart(HtmlDocument& doc, const std::string& id, const std::string& title,
               const std::vector<double>& t,
               const std::vector<std::pair<std::string, std::vector<double>>>& ys,
               const std::string& ylabel, const std::vector<Marker>& markers,
               const std::string& caption) {
  XYChart c;
  c.id = id;
  c.title = title;
  std::vector<double> all;
  for (size_t k = 0; k < ys.size(); ++k) {
    c.series.push_back({ys[k].first,
                        paletteColour(k),
                        t,
                        ys[k].second,
                        true,
                        false,
                        3,
                        k == 0 ? "" : "4 3",
                        {},
                        {},
                        {},
                        {}});
    all.insert(all.end(), ys[k].second.begin(), ys[k].second.end());
  }
  c.x = axisFor("time (s)", t, true);
  c.y = axisFor(ylabel, all, true);
  c.markers = markers;
  doc.figure(renderXY(c), caption);
}

void particleViews(HtmlDocument& doc, const json& fp, const std::string& id, bool lbox) {
  if (!fp.is_object() || !fp.contains("x_mm")) {
    doc.note("This run stores no particles: no snapshot.");
    return;
  }
  PointCloud top, side;
  for (const auto& p : fp.at("x_mm")) {
    top.a.push_back(p[0].get<double>());
    top.b.push_back(p[1].get<double>());
    side.a.push_back(p[0].get<double>());
    side.b.push_back(p[2].get<double>());
  }
  top.value = side.value = numbers(fp, "speed_m_s");
  top.id = id + "-top";
  side.id = id + "-side";
  top.title = "Particles seen from above at t = " + fixed(fp.value("time_s", 0.0), 2) + " s";
  side.title = "Particles seen from the side (y towards the viewer)";
  top.value_label = side.value_label = "speed (m/s)";
  top.ha = side.ha = axisFor("x (mm)", top.a, false);
  top.va = axisFor("y (mm)", top.b, false);
  side.va = axisFor("z (mm)", side.b, true);
  side.max_height = lbox ? 420 : 220;
  side.max_exaggeration = lbox ? 1 : 5;
  const std::string n = std::to_string(fp.value("stored", 0)) + " of " +
                        std::to_string(fp.value("total", 0)) + " particles";
  doc.figure(renderPointCloud(top),
             "The run's last step, " + n + " (every k-th by original index), coloured by speed.");
  doc.figure(renderPointCloud(side), "The same particles projected on the x-z plane.");
}

/// The surface height along x from the particles: per bin, kSurfaceQuantile of z.
std::pair<std::vector<double>, std::vector<double>> surfaceProfile(const json& fp) {
  std::vector<std::pair<double, double>> xz;
  for (const auto& p : fp.at("x_mm")) xz.push_back({p[0].get<double>(), p[2].get<double>()});
  std::vector<double> xs, hs;
  if (xz.empty()) return {xs, hs};
  double lo = xz.front().first, hi = lo;
  for (const auto& [x, z] : xz) lo = std::min(lo, x), hi = std::max(hi, x);
  for (double b = std::floor(lo / kProfileBinMm) * kProfileBinMm; b <= hi; b += kProfileBinMm) {
    std::vector<double> zs;
    for (const auto& [x, z] : xz)
      if (x >= b && x < b + kProfileBinMm) zs.push_back(z);
    if (zs.empty()) continue;
    std::sort(zs.begin(), zs.end());
    xs.push_back(b + kProfileBinMm / 2);
    hs.push_back(zs[static_cast<size_t>(kSurfaceQuantile * static_cast<double>(zs.size() - 1))]);
  }
  return {xs, hs};
}

void fibreOrientation(HtmlDocument& doc, const json& r, const std::string& id) {
  if (!r.contains("fibre_orientation") || !r.at("fibre_orientation").is_object()) return;
  const json& f = r.at("fibre_orientation");
  doc.heading(3, "Fibre orientation");
  for (const char* angle : {"theta", "phi"}) {
    if (!f.contains(angle)) continue;
    const json& a = f.at(angle);
    XYChart c;
    c.id = id + "-fibres-" + angle;
    c.title = std::string("Distribution of the fibre angle ") + angle + " [6.2, 6.3]";
    const auto x = numbers(a, "angle_deg"), y = numbers(a, "pdf_per_deg");
    c.series.push_back({"fibres", paletteColour(0), x, y, true, true, 2.5, "", {}, {}, {}, {}});
    c.x = axisFor(std::string(angle) + " (degrees)", x, true);
    c.y = axisFor("probability density (1/degree)", y, true);
    c.height = 240;
    doc.figure(renderXY(c), std::string("Probability density of ") + angle +
                                " over the run's fibres at the end of the run.");
  }
}

void slumpCharts(HtmlDocument& doc, const json& r, const std::string& id) {
  const json h = r.value("history", json::object());
  const auto t = numbers(h, "time_s");
  std::vector<Marker> marks;
  if (r.contains("t500_s") && r.at("t500_s").is_number())
    marks.push_back({r.at("t500_s").get<double>(), "t500", "#d62728"});
  if (r.contains("cone_removed_s") && r.at("cone_removed_s").is_number())
    marks.push_back({r.at("cone_removed_s").get<double>(), "cone away", "#555555"});
  if (!t.empty())
    timeChart(
        doc, id + "-spread", "Spread against time", t,
        {{"spread (mean of x and y)", numbers(h, "spread_mm")},
         {"diameter along x", numbers(h, "diameter_x_mm")},
         {"diameter along y", numbers(h, "diameter_y_mm")},
         {"500 mm", std::vector<double>(t.size(), 500.0)}},
        "spread (mm)", marks,
        "The front's diameters, sampled every 0.01 s from the start of lifting (EN 12350-8: "
        "the spread is the mean of two perpendicular diameters); t500 where it reaches 500 mm.");
  const json hp = r.value("height_profile", json::object());
  const auto rad = numbers(hp, "radius_mm"), ht = numbers(hp, "height_mm");
  if (!rad.empty()) {
    XYChart c;
    c.id = id + "-profile";
    c.title = "Height profile at the end of the run";
    c.series.push_back({"height", paletteColour(0), rad, ht, true, true, 2.5, "", {}, {}, {}, {}});
    c.x = axisFor("radius (mm)", rad, true);
    c.y = axisFor("height (mm)", ht, true);
    c.height = 240;
    doc.figure(renderXY(c),
               "The heap's height against the radius from the cone's axis (radial "
               "bins; the third-highest particle of each, plus half a spacing).");
  }
}

void lboxCharts(HtmlDocument& doc, const json& r, const std::string& id) {
  const json h = r.value("history", json::object());
  const auto t = numbers(h, "time_s");
  std::vector<Marker> marks;
  for (const char* k : {"t200_s", "t400_s", "level_off_s"})
    if (r.contains(k) && r.at(k).is_number())
      marks.push_back(
          {r.at(k).get<double>(), std::string(k).substr(0, std::string(k).size() - 2), "#d62728"});
  if (t.empty()) return;
  timeChart(doc, id + "-front", "L-box front against time", t, {{"front", numbers(h, "front_mm")}},
            "front from the gate (mm)", marks,
            "The front's distance from the gate along the trough (EN 12350-10): t200 and t400 "
            "where it passes 200 and 400 mm.");
  timeChart(
      doc, id + "-depths", "Depths H1 and H2 against time", t,
      {{"H1 (leg, by the gate)", numbers(h, "h1_mm")}, {"H2 (end of trough)", numbers(h, "h2_mm")}},
      "depth (mm)", {},
      "The depths in the vertical leg next to the gate (H1) and at the "
      "far end of the trough (H2); PL = H2/H1 at the end.");
}

}  // namespace

std::string designCommandLine(const json& in) {
  std::string s = "sccmix design";
  auto add = [&](const char* flag, const char* key) {
    if (in.contains(key) && !in.at(key).is_null()) {
      const json& v = in.at(key);
      s += std::string(" ") + flag + " " +
           (v.is_string()   ? v.get<std::string>()
            : v.is_number() ? core::formatNumber(v.get<double>())
                            : v.dump());
    }
  };
  if (in.contains("strength_mpa"))
    add("--strength-mpa", "strength_mpa");
  else if (in.contains("strength_class"))
    add("--class", "strength_class");
  else
    add("--grade", in.contains("grade_query") ? "grade_query" : "grade");
  add("--target-viscosity", "target_viscosity_pa_s");
  add("--target-t500", "target_t500_s");
  add("--count", "count");
  add("--fibres", "fibres_volume_fraction");
  add("--objective", "objective");
  if (in.value("air_pct", 0.0) != 0) add("--air", "air_pct");
  if (in.value("tolerance_pct", 5.0) != 5.0) add("--tolerance", "tolerance_pct");
  return s;
}

void designHeader(HtmlDocument& doc, const json& d, const std::string& ref,
                  const std::string& created) {
  const json in = d.value("inputs", json::object());
  const json res = d.value("results", json::object());
  std::vector<std::vector<std::string>> rows = {
      {"grade", figure(res, "grade", 0, "")},
      {"cube strength of the grade", figure(res, "cube_strength_mpa", 1, " MPa")},
      {"objective", figure(res, "objective", 0, "")},
      {"target viscosity without fibres", figure(res, "target_viscosity_pa_s", 2, " Pa s")},
      {"why this target", figure(res, "target_reason", 0, "")},
      {"mixes found", std::to_string(res.value("mixes", json::array()).size()) + " of " +
                          figure(res, "requested", 0, "")},
      {"min. distance between mixes", figure(res, "min_pairwise_distance", 3, "")}};
  if (res.contains("strength_target")) {
    const json& t = res.at("strength_target");
    rows.push_back({"characteristic cube strength f_ck",
                    figure(t, "characteristic_cube_strength_mpa", 1, " MPa")});
    rows.push_back({"target mean strength (constraint)",
                    figure(t, "target_mean_cube_strength_mpa", 1, " MPa")});
    rows.push_back({"interpolation", figure(t, "rule", 0, "")});
  }
  doc.table({"design", ref}, rows,
            "Stored " + created + " by `" + designCommandLine(in) + "`; every mix is exactly 1 m3.",
            false);
}

void runSection(HtmlDocument& doc, const SimulationRunRecord& run, const std::string& id,
                const ReportContext& rc) {
  json r;
  try {
    r = json::parse(run.results_json);
  } catch (const json::exception&) {
    throw core::FileError("run:" + std::to_string(run.id) + ": its results are not valid JSON");
  }
  const bool lbox = run.scene == "lbox";
  std::vector<std::vector<std::string>> rows = {
      {"scene", run.scene},
      {"recipe", figure(r, "recipe", 0, "")},
      {"particles, spacing",
       figure(r, "particles", 0, "") + ", " + figure(r, "spacing_mm", 2, " mm")},
      {"simulated, steps",
       figure(r, "simulated_time_s", 3, " s") + ", " + figure(r, "steps", 0, "")},
      {"density, plastic viscosity", figure(r, "density_kg_m3", 0, " kg/m3") + ", " +
                                         figure(r, "plastic_viscosity_pa_s", 3, " Pa s")},
      {"yield stress", figure(r, "yield_stress_pa", 2, " Pa") + " (" +
                           figure(r, "yield_stress_source", 0, "") + ")"},
      {"wall friction", figure(r, "wall_friction_n_s_m", 2, " N s/m") + ", layer " +
                            figure(r, "wall_friction_layer_mm", 1, " mm")}};
  if (lbox) {
    for (const auto& [label, key, d, unit] :
         std::vector<std::tuple<std::string, const char*, int, std::string>>{
             {"t200", "t200_s", 3, " s"},
             {"t400", "t400_s", 3, " s"},
             {"level-off", "level_off_s", 3, " s"},
             {"H1 / H2", "h1_mm", 1, " mm"},
             {"PL = H2/H1", "passing_ratio", 3, ""},
             {"PL class", "pl_class", 0, ""},
             {"front", "front_mm", 1, " mm"},
             {"behind the bars", "behind_bars_pct", 2, " %"}})
      rows.push_back({label, label == "H1 / H2"
                                 ? figure(r, "h1_mm", 1, "") + " / " + figure(r, "h2_mm", 1, " mm")
                                 : figure(r, key, d, unit)});
  } else {
    for (const auto& [label, key, d, unit] :
         std::vector<std::tuple<std::string, const char*, int, std::string>>{
             {"t500", "t500_s", 3, " s"},
             {"spread at the end", "spread_mm", 1, " mm"},
             {"final spread", "final_spread_mm", 1, " mm"},
             {"stopped", "stopped", 0, ""},
             {"blocking step P_J", "blocking_step_mm", 2, " mm"},
             {"PJ class", "pj_class", 0, ""},
             {"SF - SF_J", "sf_minus_sfj_mm", 1, " mm"},
             {"blocking", "blocking_rating", 0, ""},
             {"max volume error", "max_volume_error_pct", 3, " %"}})
      if (r.contains(key)) rows.push_back({label, figure(r, key, d, unit)});
  }
  doc.table({"run:" + std::to_string(run.id), run.created_utc}, rows,
            "Stored by `sccmix simulate " + run.scene + " " + figure(r, "recipe", 0, "") +
                " ...` (" + rc.version + "); " + fixed(run.wall_time_s, 1) + " s wall time.",
            false);
  if (lbox)
    lboxCharts(doc, r, id);
  else
    slumpCharts(doc, r, id);
  if (r.contains("final_particles") && r.at("final_particles").is_object()) {
    if (lbox) {
      const auto [xs, hs] = surfaceProfile(r.at("final_particles"));
      XYChart c;
      c.id = id + "-surface";
      c.title = "Surface height along the box at the end of the run";
      c.series.push_back(
          {"surface", paletteColour(0), xs, hs, true, true, 2.5, "", {}, {}, {}, {}});
      c.x = axisFor("x from the back of the leg (mm)", xs, true);
      c.y = axisFor("height (mm)", hs, true);
      c.height = 240;
      doc.figure(renderXY(c),
                 "Height profile: per 10 mm of x, the 95th percentile of the stored "
                 "particles' heights.");
    }
    particleViews(doc, r.at("final_particles"), id, lbox);
  } else {
    doc.note("This run stores no particles (runs stored before sccmix kept them): no snapshot.");
  }
  fibreOrientation(doc, r, id);
}

}  // namespace sccmix::app::report

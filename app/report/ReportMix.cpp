// The report's sections of recipes and designed mixes (ReportSections.h).
#include <algorithm>
#include <cmath>

#include "TextTable.h"
#include "report/ReportSections.h"
#include "report/Svg.h"

namespace sccmix::app::report {

namespace {

/// Samples of the correlation curve across the chart.
constexpr int kCurveSamples = 80;

std::vector<std::string> constituentNames(const std::vector<MixFigures>& mixes) {
  std::vector<std::string> names;
  for (const auto& m : mixes)
    for (const auto& v : m.summary.volumes)
      if (std::find(names.begin(), names.end(), v.name) == names.end()) names.push_back(v.name);
  return names;
}

const core::ConstituentVolume* volumeOf(const MixFigures& m, const std::string& name) {
  for (const auto& v : m.summary.volumes)
    if (v.name == name) return &v;
  return nullptr;
}

void composition(HtmlDocument& doc, const std::vector<MixFigures>& mixes, const std::string& id) {
  doc.heading(3, "Composition");
  std::vector<std::string> header = {"constituent"};
  for (const auto& m : mixes) {
    header.push_back(m.label + " (kg/m3)");
    header.push_back(m.label + " (L/m3)");
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& n : constituentNames(mixes)) {
    std::vector<std::string> r = {n};
    for (const auto& m : mixes) {
      const auto* v = volumeOf(m, n);
      r.push_back(v ? fixed(v->mass_kg_m3, 1) : "-");
      r.push_back(v ? fixed(1e3 * v->volume_m3, 1) : "-");
    }
    rows.push_back(r);
  }
  std::vector<std::string> total = {"total"};
  for (const auto& m : mixes) {
    total.push_back(fixed(m.summary.total_mass_kg, 1));
    total.push_back(fixed(1e3 * m.summary.total_volume_m3, 1));
  }
  rows.push_back(total);
  std::vector<std::string> ratios = {"w/b, w/c, SP/w, paste/solids"};
  for (const auto& m : mixes) {
    ratios.push_back(fixed(m.summary.water_to_binder, 3) + ", " +
                     fixed(m.summary.water_to_cement, 3));
    ratios.push_back(fixed(m.summary.superplasticiser_to_water, 3) + ", " +
                     fixed(m.summary.paste_to_solids, 3));
  }
  rows.push_back(ratios);
  doc.table(header, rows,
            "Masses per m3 of concrete and their volumes (mass / density, litres per m3).");
  StackedBars bars;
  bars.id = id + "-composition";
  bars.title = "Composition by volume";
  bars.x = {"volume (% of 1 m3)", 0, 100, false, {}};
  double most = 100;
  for (const auto& m : mixes) {
    std::vector<std::pair<std::string, double>> parts;
    for (const auto& v : m.summary.volumes) parts.push_back({v.name, 100 * v.volume_m3});
    bars.rows.push_back({m.label, parts});
    most = std::max(most, 100 * m.summary.total_volume_m3);
  }
  bars.x.max = most > 100 + 1e-9 ? std::ceil(most / 5) * 5 : 100;
  doc.figure(renderStackedBars(bars),
             "Each constituent's volume (mass / density) as a share of 1 m3, finest solids "
             "first as listed in the recipe; fibres and air where the mix has them.");
}

void viscositySteps(HtmlDocument& doc, const std::vector<MixFigures>& mixes,
                    const std::string& id) {
  doc.heading(3, "Plastic viscosity, step by step");
  BarChart c;
  c.id = id + "-viscosity";
  c.title = "Plastic viscosity after each step (Ghanbari & Karihaloo 2009)";
  std::vector<double> all;
  c.categories.push_back("paste");
  for (const auto& s : mixes.front().viscosity.steps) c.categories.push_back(s.phase);
  for (const auto& m : mixes) {
    std::vector<double> v = {m.viscosity.paste_viscosity_pa_s};
    for (const auto& cat : std::vector<std::string>(c.categories.begin() + 1, c.categories.end())) {
      double val = NAN;
      for (const auto& s : m.viscosity.steps)
        if (s.phase == cat) val = s.viscosity_pa_s;
      v.push_back(val);
    }
    all.insert(all.end(), v.begin(), v.end());
    c.series.push_back({m.label, v});
  }
  double lo = 1e300, hi = 0;
  for (double v : all)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  c.y = {"plastic viscosity (Pa s, log scale)",
         std::pow(10.0, std::floor(std::log10(lo))),
         std::pow(10.0, std::ceil(std::log10(hi))),
         true,
         {}};
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : mixes)
    rows.push_back({m.label, fixed(m.viscosity.paste_viscosity_pa_s, 3),
                    m.band && m.viscosity.paste_viscosity_source == "recipe"
                        ? "recipe (the paste model's, at design)"
                        : m.viscosity.paste_viscosity_source,
                    fixed(m.viscosity.plastic_viscosity_without_fibres_pa_s, 2),
                    fixed(m.viscosity.plastic_viscosity_pa_s, 2)});
  doc.table({"mix", "paste (Pa s)", "paste from", "without fibres (Pa s)", "with fibres (Pa s)"},
            rows, "", true);
  doc.figure(renderBars(c),
             "The stepwise micromechanical model [4.1]-[4.5]: the paste's viscosity, then the "
             "viscosity after each solid phase is added (finest first), then fibres; computed by "
             "sccmix viscosity.");
}

void strength(HtmlDocument& doc, const std::vector<MixFigures>& mixes, const std::string& id,
              const ReportContext& rc, std::optional<double> target) {
  if (mixes.front().strengths.empty()) return;
  doc.heading(3, "Compressive strength");
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : mixes)
    for (const auto& p : m.strengths)
      rows.push_back(
          {m.label, p.model,
           fixed(p.cube_strength_mpa, 1) + " +- " + fixed(p.cube_strength_uncertainty_mpa, 1),
           fixed(p.cylinder_strength_mpa, 1) + " +- " +
               fixed(p.cylinder_strength_uncertainty_mpa, 1),
           fixed(p.characteristic_cube_strength_mpa, 1) + " / " +
               fixed(p.characteristic_cylinder_strength_mpa, 1),
           p.strength_class.value_or("below C8/10"), p.extrapolated ? "yes" : "no"});
  doc.table({"mix", "model", "cube (MPa)", "cylinder (MPa)", "f_ck cube / cyl (MPa)",
             "EN 206 class", "extrapolated"},
            rows,
            "Predicted mean 28-day strength +- 1 sigma (standard error of a new mix by the "
            "calibrated model); f_ck = mean - " +
                fixed(rc.strength->margin_mpa, 1) +
                " MPa; the class is the highest EN 206 class "
                "both characteristic strengths meet (sccmix strength).");
  XYChart c;
  c.id = id + "-strength";
  c.title = "Predicted mean cube strength, +-2 sigma";
  std::vector<double> ys, xs;
  for (size_t k = 0; k < rc.strength->models.size(); ++k) {
    Series s;
    s.name = rc.strength->models[k].model->id();
    s.colour = paletteColour(k);
    s.line = false;
    s.markers = true;
    s.marker_radius = 4;
    for (size_t i = 0; i < mixes.size(); ++i) {
      if (k >= mixes[i].strengths.size()) continue;
      const auto& p = mixes[i].strengths[k];
      const double x = static_cast<double>(i + 1) + 0.12 * (static_cast<double>(k) - 0.5);
      s.x.push_back(x);
      s.y.push_back(p.cube_strength_mpa);
      s.y_lo.push_back(p.cube_strength_mpa - 2 * p.cube_strength_uncertainty_mpa);
      s.y_hi.push_back(p.cube_strength_mpa + 2 * p.cube_strength_uncertainty_mpa);
      ys.push_back(s.y_lo.back());
      ys.push_back(s.y_hi.back());
    }
    c.series.push_back(s);
  }
  if (target) {
    c.series.push_back({"target mean " + fixed(*target, 1) + " MPa",
                        "#d62728",
                        {0.5, static_cast<double>(mixes.size()) + 0.5},
                        {*target, *target},
                        true,
                        false,
                        3,
                        "5 3",
                        {},
                        {},
                        {},
                        {}});
    ys.push_back(*target);
  }
  c.x = {"mix (as in the tables above)", 0.5, static_cast<double>(mixes.size()) + 0.5, false, {}};
  for (size_t i = 1; i <= mixes.size(); ++i) c.x.ticks.push_back(static_cast<double>(i));
  c.y = axisFor("mean 28-day cube strength (MPa)", ys, true);
  c.height = 260;
  doc.figure(renderXY(c),
             "Each model's prediction with its 95 % interval (+-2 sigma); models "
             "and constants from data/strength_model.json, calibrated on the "
             "reference mixes (sccmix strength fit).");
}

void classes(HtmlDocument& doc, const std::vector<MixFigures>& mixes) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : mixes) {
    std::string fresh;
    for (const auto& [f, c] : m.classes.asMap()) fresh += (fresh.empty() ? "" : " ") + c;
    rows.push_back({m.label, fresh.empty() ? "-" : fresh,
                    m.strengths.empty() ? "-" : m.strengths.front().strength_class.value_or("-")});
  }
  doc.table({"mix", "fresh (EN 206, from predicted t500)", "compressive (EN 206)"}, rows,
            "EN 206 classes: VS from the predicted t500 (data/classes.json); the compressive "
            "class by the default strength model.",
            false);
}

}  // namespace

MixFigures mixFigures(const core::Recipe& recipe, const std::string& label, bool estimated,
                      const ReportContext& rc) {
  MixFigures m;
  m.label = label;
  m.recipe = recipe;
  m.summary = core::computeRecipeSummary(recipe, {1.0, 1.0});
  core::ViscosityOptions vo;
  vo.paste_model = rc.app->pasteModel();
  m.viscosity = core::estimateViscosity(recipe, vo);
  if (rc.strength) {
    m.strengths.push_back(core::predictStrength(*rc.strength, recipe));
    for (const auto& cm : rc.strength->models)
      if (cm.model->id() != rc.strength->default_model)
        m.strengths.push_back(core::predictStrength(*rc.strength, recipe, cm.model->id()));
  }
  const double eta = m.viscosity.plastic_viscosity_pa_s;
  // at the mix's own viscosity and fresh density and the source's yield stress, as the design
  auto predict = [&](double e) { return rc.flow->predict(e, m.summary.fresh_density_kg_m3); };
  m.predicted = predict(eta);
  const bool modelled = estimated || m.viscosity.paste_viscosity_source.rfind("model:", 0) == 0;
  if (modelled && rc.paste_model_rms > 0)
    m.band = FlowBand{rc.paste_model_rms, predict(eta * (1 - rc.paste_model_rms)),
                      predict(eta * (1 + rc.paste_model_rms))};
  core::FreshProperties fp;
  fp.t500_s = m.predicted.t500_s;
  m.classes = core::classifyFresh(rc.rules, fp);
  return m;
}

namespace {

struct FlowColumn {
  const char* id;
  const char* name;
  int output;  ///< 0 t500, 1 t200, 2 t400, 3 level-off (core/FlowTimeSurrogate.h)
  std::optional<double> core::FlowTimePrediction::*time;
  std::optional<double> core::FlowTimePrediction::*sd;
};

/// The viscosities the source sampled for output k: its own rows' range, else all rows'.
std::pair<double, double> sampledViscosities(const core::FlowTimeSurrogate& s, int k) {
  const auto& own = s.outputRanges()[static_cast<std::size_t>(k)];
  const core::FlowInputRanges& r = own ? *own : s.ranges();
  return {r.min[0], r.max[0]};
}

/// The source's curve along the viscosity over [eta0, eta1] (the sampled viscosities: no
/// extrapolated curve) at the first mix's density and the source's yield stress, with the
/// curves of +- one sd.
std::vector<Series> sourceCurves(double eta0, double eta1, const MixFigures& first,
                                 const ReportContext& rc, const FlowColumn& col) {
  Series mean{"source at " + fixed(first.summary.fresh_density_kg_m3, 0) + " kg/m3",
              "#555555",
              {},
              {},
              true,
              false,
              3,
              "",
              {},
              {},
              {},
              {}};
  Series lo{"- one sd", "#999999", {}, {}, true, false, 3, "4 3", {}, {}, {}, {}};
  Series hi{"+ one sd", "#999999", {}, {}, true, false, 3, "4 3", {}, {}, {}, {}};
  for (int i = 0; i <= kCurveSamples; ++i) {
    const double e = eta0 + (eta1 - eta0) * i / kCurveSamples;
    const core::FlowTimePrediction p = rc.flow->predict(e, first.summary.fresh_density_kg_m3);
    if (!(p.*col.time)) continue;
    mean.x.push_back(e);
    mean.y.push_back(std::max(0.0, *(p.*col.time)));
    if (!(p.*col.sd)) continue;
    lo.x.push_back(e);
    lo.y.push_back(std::max(0.0, *(p.*col.time) - *(p.*col.sd)));
    hi.x.push_back(e);
    hi.y.push_back(*(p.*col.time) + *(p.*col.sd));
  }
  std::vector<Series> out{mean};
  if (!lo.x.empty()) {
    out.push_back(lo);
    out.push_back(hi);
  }
  return out;
}

void flowChart(HtmlDocument& doc, const std::vector<MixFigures>& mixes, const std::string& id,
               const ReportContext& rc, const FlowColumn& col) {
  const auto [etaLo, etaHi] = sampledViscosities(*rc.flow->surrogate, col.output);
  std::vector<double> xs{etaLo, etaHi}, ys;
  for (const auto& m : mixes) {
    xs.push_back(m.predicted.plastic_viscosity_pa_s * (m.band ? 1 + m.band->sigma : 1));
    xs.push_back(m.predicted.plastic_viscosity_pa_s * (m.band ? 1 - m.band->sigma : 1));
    if (m.predicted.*col.time)
      ys.push_back(*(m.predicted.*col.time) + (m.predicted.*col.sd).value_or(0.0));
    if (m.band && (m.band->high.*col.time)) ys.push_back(*(m.band->high.*col.time));
  }
  ys.push_back(0.0);
  const std::vector<Series> curves = sourceCurves(etaLo, etaHi, mixes.front(), rc, col);
  for (const Series& cv : curves) ys.insert(ys.end(), cv.y.begin(), cv.y.end());
  XYChart c;
  c.id = id + "-" + col.id;
  c.title = std::string(col.name) + " against plastic viscosity";
  c.x = axisFor("plastic viscosity (Pa s)", xs, true);
  c.y = axisFor(std::string(col.name) + " (s)", ys, true);
  c.height = 250;
  c.series.insert(c.series.end(), curves.begin(), curves.end());
  for (size_t i = 0; i < mixes.size(); ++i) {
    const MixFigures& m = mixes[i];
    if (!(m.predicted.*col.time)) continue;
    Series s{m.label,
             paletteColour(i + 1),
             {m.predicted.plastic_viscosity_pa_s},
             {*(m.predicted.*col.time)},
             false,
             true,
             4.5,
             "",
             {},
             {},
             {},
             {}};
    if (m.band && (m.band->low.*col.time) && (m.band->high.*col.time)) {
      s.x_lo = {m.band->low.plastic_viscosity_pa_s};
      s.x_hi = {m.band->high.plastic_viscosity_pa_s};
      s.y_lo = {*(m.band->low.*col.time)};
      s.y_hi = {*(m.band->high.*col.time)};
    }
    c.series.push_back(s);
  }
  c.markers.push_back({etaLo, "sampled range", "#999999"});
  c.markers.push_back({etaHi, "", "#999999"});
  doc.figure(renderXY(c),
             std::string(col.name) + " predicted by " + rc.flow->surrogate->source() + " (" +
                 rc.flow->model +
                 ") at each mix's plastic viscosity (with fibres) and fresh density, " +
                 fixed(rc.flow->yield_stress_pa, 0) + " Pa (" + rc.flow->yield_stress_source +
                 "); the curves, over the viscosities the tables sampled (dotted), are at the "
                 "first mix's density, +- one sd dashed" +
                 (mixes.front().band ? "; the bars span the viscosity and time at the paste "
                                       "model's rms error (+-" +
                                           fixed(100 * mixes.front().band->sigma, 0) + " %)"
                                     : "") +
                 ".");
}

void flowTimes(HtmlDocument& doc, const std::vector<MixFigures>& mixes, const std::string& id,
               const ReportContext& rc) {
  doc.heading(3, "Predicted flow times");
  std::vector<std::vector<std::string>> rows;
  auto t = [](const std::optional<double>& v, const std::optional<double>& sd, bool ex) {
    return v ? timeWithSd(v, sd, 2) + (ex ? "*" : "") : std::string("-");
  };
  for (const auto& m : mixes) {
    const auto& p = m.predicted;
    std::string band = "-";
    if (m.band && m.band->low.t500_s && m.band->high.t500_s)
      band = fixed(*m.band->low.t500_s, 2) + " - " + fixed(*m.band->high.t500_s, 2);
    rows.push_back({m.label, fixed(p.plastic_viscosity_pa_s, 2),
                    fixed(m.summary.fresh_density_kg_m3, 0),
                    t(p.t500_s, p.t500_sd_s, p.outputExtrapolated(0)), band,
                    t(p.t200_s, p.t200_sd_s, p.outputExtrapolated(1)),
                    t(p.t400_s, p.t400_sd_s, p.outputExtrapolated(2)),
                    t(p.level_off_s, p.level_off_sd_s, p.outputExtrapolated(3))});
  }
  doc.table({"mix", "eta (Pa s)", "density (kg/m3)", "t500 (s)", "t500 band (s)", "L-box t200 (s)",
             "t400 (s)", "level-off (s)"},
            rows,
            "From " + rc.flow->surrogate->source() + " (" + rc.flow->model + ", " +
                rc.flow->origin + "), at each mix's viscosity and density and " +
                fixed(rc.flow->yield_stress_pa, 0) +
                " Pa; +- one sd of a new run; * extrapolated beyond the sampled ranges.");
  const FlowColumn cols[] = {
      {"t500", "slump-flow t500", 0, &core::FlowTimePrediction::t500_s,
       &core::FlowTimePrediction::t500_sd_s},
      {"t200", "L-box t200", 1, &core::FlowTimePrediction::t200_s,
       &core::FlowTimePrediction::t200_sd_s},
      {"t400", "L-box t400", 2, &core::FlowTimePrediction::t400_s,
       &core::FlowTimePrediction::t400_sd_s},
      {"level-off", "L-box level-off time", 3, &core::FlowTimePrediction::level_off_s,
       &core::FlowTimePrediction::level_off_sd_s}};
  for (const auto& col : cols) {
    bool any = false;
    for (const auto& m : mixes) any = any || (m.predicted.*col.time).has_value();
    if (any) flowChart(doc, mixes, id, rc, col);
  }
}

}  // namespace

void mixesSection(HtmlDocument& doc, const std::vector<MixFigures>& mixes, const std::string& id,
                  const ReportContext& rc, std::optional<double> target_mean_mpa) {
  if (mixes.empty()) return;
  composition(doc, mixes, id);
  viscositySteps(doc, mixes, id);
  strength(doc, mixes, id, rc, target_mean_mpa);
  classes(doc, mixes);
  flowTimes(doc, mixes, id, rc);
}

}  // namespace sccmix::app::report

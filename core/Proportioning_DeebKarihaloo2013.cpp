#include "Proportioning_DeebKarihaloo2013.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "Errors.h"
#include "Surrogate_Monotone1D.h"

namespace sccmix::core {

void phasesFromT(double target, double eta_p, const std::vector<PhaseShare>& t,
                 const SuspensionParameters& model, double product_tolerance, double& u, double& x,
                 std::vector<PhasePhi>& phi) {
  if (t.empty()) throw InputError("t", "[]", "give one t_i per solid phase [7.4]");
  double prod = 1;
  for (size_t i = 0; i < t.size(); ++i) {
    if (!(t[i].t > 0) || !std::isfinite(t[i].t))
      throw InputError("t[" + std::to_string(i) + "] (" + t[i].phase + ")", formatNumber(t[i].t),
                       "must be > 0");
    prod *= t[i].t;
  }
  if (std::abs(prod - 1.0) > product_tolerance)
    throw InputError(
        "t", "product " + formatNumber(prod),
        "the product of the t_i must be 1 [7.5] (to " + formatNumber(product_tolerance) + ")");
  const double n = static_cast<double>(t.size());
  const double pm = model.max_packing;
  // [7.2] -> [7.3]: prod (1 - phi_i/pm) = (eta_p/eta_NF)^(1/([eta] pm))
  u = std::pow(pm, n) * std::pow(eta_p / target, 1.0 / (model.intrinsic_viscosity * pm));
  x = std::pow(u, 1.0 / n);  // [7.4], with prod t_i = 1 [7.5]
  phi.clear();
  for (size_t i = 0; i < t.size(); ++i) {
    const double p = pm - t[i].t * x;  // [7.4]
    if (!(p > 0 && p < pm))
      throw InputError("t[" + std::to_string(i) + "] (" + t[i].phase + ")", formatNumber(t[i].t),
                       "gives phi = " + formatNumber(p) + ", outside (0, " + formatNumber(pm) +
                           "); t_i must be below phi_m/x = " + formatNumber(pm / x));
    phi.push_back({t[i].phase, t[i].t, p});
  }
}

Proportioning_DeebKarihaloo2013::Proportioning_DeebKarihaloo2013(ProportioningInput in,
                                                                 const MaterialLibrary& lib)
    : in_(std::move(in)), lib_(lib) {
  auto positive = [](const char* field, double v) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError(field, formatNumber(v), "must be > 0");
  };
  positive("target_viscosity_pa_s", in_.target_viscosity_pa_s);
  positive("cement_kg_m3", in_.cement_kg_m3);
  positive("water_kg_m3", in_.water_kg_m3);
  if (!(in_.superplasticiser_kg_m3 >= 0))
    throw InputError("superplasticiser_kg_m3", formatNumber(in_.superplasticiser_kg_m3),
                     "must be >= 0");
  positive("water_to_binder", in_.water_to_binder);
  if (!(in_.superplasticiser_to_water >= 0))
    throw InputError("superplasticiser_to_water", formatNumber(in_.superplasticiser_to_water),
                     "must be >= 0");
  if (!(in_.tolerance > 0 && in_.tolerance < 1))
    throw InputError("tolerance", formatNumber(in_.tolerance), "must be in (0, 1)");
  if (in_.max_trials < 1)
    throw InputError("max_trials", std::to_string(in_.max_trials), "must be >= 1");
  if (!(in_.min_cement_kg_m3 < in_.max_cement_kg_m3))
    throw InputError("min_cement_kg_m3", formatNumber(in_.min_cement_kg_m3),
                     "must be below max_cement_kg_m3 = " + formatNumber(in_.max_cement_kg_m3));
  if (!(in_.fibres_volume_fraction >= 0 && in_.fibres_volume_fraction < 0.2))
    throw InputError("fibres_volume_fraction", formatNumber(in_.fibres_volume_fraction),
                     "must be in [0, 0.2)");
  if (in_.fibres_volume_fraction > 0 &&
      !(in_.fibre_diameter_m > 0 && in_.fibre_length_m > in_.fibre_diameter_m))
    throw InputError(
        "fibre_length_mm / fibre_diameter_mm",
        formatNumber(in_.fibre_length_m * 1e3) + " / " + formatNumber(in_.fibre_diameter_m * 1e3),
        "need length > diameter > 0");
  if (in_.correlation) validateCorrelationTable(*in_.correlation);
  lib_.get(in_.cement, "cement");
  lib_.get(in_.water, "water");
  lib_.get(in_.superplasticiser, "superplasticiser");

  // Phases: every t names a solid material, once.
  std::set<std::string> seen;
  for (size_t i = 0; i < in_.t.size(); ++i) {
    const std::string field = "t[" + std::to_string(i) + "].phase";
    const Material& m = lib_.get(in_.t[i].phase, field);
    if (!isSolidPhaseKind(m.kind))
      throw InputError(field, "\"" + in_.t[i].phase + "\"",
                       std::string("is a ") + toString(m.kind) + ", not a solid phase");
    if (!seen.insert(in_.t[i].phase).second)
      throw InputError(field, "\"" + in_.t[i].phase + "\"", "phase listed twice");
  }
  if (in_.order.empty()) {
    for (const auto& s : in_.t) order_.push_back(s.phase);
  } else {
    std::set<std::string> in_order;
    for (const auto& p : in_.order) {
      if (!seen.count(p))
        throw InputError("order", "\"" + p + "\"", "not one of the phases given a t_i");
      if (!in_order.insert(p).second)
        throw InputError("order", "\"" + p + "\"", "phase listed twice");
    }
    if (in_order.size() != seen.size())
      throw InputError("order", std::to_string(in_order.size()) + " phases",
                       "must list all " + std::to_string(seen.size()) + " phases given a t_i");
    order_ = in_.order;
  }

  // eta_p of step 2.
  if (in_.paste_viscosity_pa_s) {
    positive("paste_viscosity_pa_s", *in_.paste_viscosity_pa_s);
    etaP_ = *in_.paste_viscosity_pa_s;
  } else if (in_.paste_model) {
    PasteComposition p;
    p.cement_kg_m3 = in_.cement_kg_m3;
    p.water_kg_m3 = in_.water_kg_m3;
    p.superplasticiser_kg_m3 = in_.superplasticiser_kg_m3;
    p.cement_density_kg_m3 = lib_.get(in_.cement, "cement").density_kg_m3;
    p.water_density_kg_m3 = lib_.get(in_.water, "water").density_kg_m3;
    p.superplasticiser_density_kg_m3 =
        lib_.get(in_.superplasticiser, "superplasticiser").density_kg_m3;
    const PasteEstimate e = in_.paste_model->estimate(p);
    if (!e.applies)
      throw InputError(
          "paste_viscosity_pa_s", "missing",
          "paste model \"" + in_.paste_model->name() + "\" does not apply: " + e.reason);
    etaP_ = e.viscosity_pa_s;
  } else {
    throw InputError("paste_viscosity_pa_s", "missing", "give a paste viscosity or a paste model");
  }
  if (!(etaP_ < in_.target_viscosity_pa_s))
    throw InputError("target_viscosity_pa_s", formatNumber(in_.target_viscosity_pa_s),
                     "must exceed the paste viscosity " + formatNumber(etaP_) + " Pa s");
  phasesFromT(in_.target_viscosity_pa_s, etaP_, in_.t, in_.design_model, in_.product_tolerance, u_,
              x_, phi_);
}

ProportioningTrial Proportioning_DeebKarihaloo2013::trial(double cement, int number) const {
  if (!(cement > 0)) throw InputError("cement_kg_m3", formatNumber(cement), "must be > 0");
  ProportioningTrial tr;
  tr.trial = number;
  tr.cement_kg_m3 = cement;

  const Material& mc = lib_.get(in_.cement, "cement");
  const Material& mw = lib_.get(in_.water, "water");
  const Material& msp = lib_.get(in_.superplasticiser, "superplasticiser");
  std::map<std::string, double> phi_of;
  for (const auto& p : phi_) phi_of[p.phase] = p.phi;

  // Steps 3-4: v_i = phi_i/(1 - phi_i) v_0 from the reference liquid on.
  double v0 = cement / mc.density_kg_m3 + in_.water_kg_m3 / mw.density_kg_m3 +
              in_.superplasticiser_kg_m3 / msp.density_kg_m3;
  std::vector<std::pair<std::string, double>> solids;
  double crm = 0;
  for (const auto& name : order_) {
    const Material& m = lib_.get(name, "order");
    const double phi = phi_of.at(name);
    const double v = phi / (1.0 - phi) * v0;  // from [4.2]
    solids.push_back({name, v * m.density_kg_m3});
    if (m.kind == MaterialKind::Crm) crm += v * m.density_kg_m3;
    v0 += v;
  }
  // Steps 5-6.
  const double water = in_.water_to_binder * (cement + crm);
  const double sp = in_.superplasticiser_to_water * water;

  tr.kg_per_m3.push_back({in_.cement, cement});
  for (const auto& s : solids) tr.kg_per_m3.push_back(s);
  tr.kg_per_m3.push_back({in_.water, water});
  tr.kg_per_m3.push_back({in_.superplasticiser, sp});

  Recipe& r = tr.recipe;
  r.id = "proportioning_trial_" + std::to_string(number);
  r.name = "Deeb-Karihaloo proportioning, trial " + std::to_string(number);
  r.viscosity_order = order_;  // the addition order of steps 3-4, so the viscosity reproduces
  for (const auto& [name, mass] : tr.kg_per_m3) {
    const Material& m = lib_.get(name, "kg_per_m3." + name);
    r.constituents.push_back({name, m.name, m.kind, m.phase, m.phase_order, mass, m.density_kg_m3});
  }
  if (in_.fibres_volume_fraction > 0)
    r.fibres = Fibres{in_.fibres_volume_fraction, in_.fibre_length_m, in_.fibre_diameter_m,
                      in_.fibre_density_kg_m3};
  for (const auto& c : r.constituents) tr.volume_m3 += c.volumeM3();
  if (r.fibres) tr.volume_m3 += r.fibres->volume_fraction;

  // Step 7.
  tr.paste_viscosity_pa_s = etaP_;
  tr.paste_viscosity_source = "input";
  if (in_.paste_model) {
    const PasteEstimate e = in_.paste_model->estimate(pasteOf(r));
    if (!e.applies)
      throw InputError(
          "paste_viscosity_pa_s", "trial " + std::to_string(number),
          "paste model \"" + in_.paste_model->name() + "\" does not apply: " + e.reason);
    tr.paste_viscosity_pa_s = e.viscosity_pa_s;
    tr.paste_viscosity_source = "model:" + in_.paste_model->name();
  }
  r.paste_viscosity_pa_s = tr.paste_viscosity_pa_s;

  // Step 8. Its model checks the amounts (volume within 100 % of the nominal 1 m3): steps
  // 3-4 break it when the target needs solids packed so close to phi_m that they take several
  // times the volume of the concrete.
  ViscosityResult v;
  try {
    v = estimateViscosity(r, checkOptions());
  } catch (const InputError& e) {
    if (e.field() != "total volume") throw;
    double phiMax = 0;
    for (const auto& ph : phi_) phiMax = std::max(phiMax, ph.phi);
    throw InputError("target viscosity", formatNumber(in_.target_viscosity_pa_s) + " Pa s",
                     "out of reach: in trial " + std::to_string(number) + " (cement " +
                         formatNumber(cement) + " kg/m3) steps 3-4 pack the solids up to phi " +
                         formatNumber(phiMax) + " (phi_m " +
                         formatNumber(in_.design_model.max_packing) + "), which takes " +
                         formatNumber(tr.volume_m3) +
                         " m3 per nominal m3; give a lower target or a more viscous paste "
                         "(step 2's paste viscosity " +
                         formatNumber(etaP_) + " Pa s)");
  }
  tr.steps = v.steps;
  tr.plastic_viscosity_without_fibres_pa_s = v.plastic_viscosity_without_fibres_pa_s;
  tr.plastic_viscosity_pa_s = v.plastic_viscosity_pa_s;
  tr.fibre_factor = v.plastic_viscosity_pa_s / v.plastic_viscosity_without_fibres_pa_s;
  tr.error_pct = (tr.plastic_viscosity_without_fibres_pa_s - in_.target_viscosity_pa_s) /
                 in_.target_viscosity_pa_s * 100.0;
  tr.within_tolerance = std::abs(tr.error_pct) <= in_.tolerance * 100.0;
  return tr;
}

ViscosityOptions Proportioning_DeebKarihaloo2013::checkOptions() const {
  ViscosityOptions opt;
  opt.suspension = in_.check_model;
  for (const auto& name : order_) {
    const std::string& ph = lib_.get(name, "order").phase;
    if (std::find(opt.order.begin(), opt.order.end(), ph) == opt.order.end())
      opt.order.push_back(ph);
  }
  return opt;
}

namespace {

/// The recipe with every volume divided by `volume_m3`: masses per m3 and the fibres' volume
/// fraction alike, so that it fills exactly 1 m3.
Recipe scaledToUnitVolume(Recipe r, double volume_m3) {
  for (auto& c : r.constituents) c.mass_kg_m3 /= volume_m3;
  if (r.fibres) r.fibres->volume_fraction /= volume_m3;
  return r;
}

}  // namespace

ProportioningResult Proportioning_DeebKarihaloo2013::run() const {
  ProportioningResult res;
  res.u = u_;
  res.x = x_;
  res.phi = phi_;
  const double target = in_.target_viscosity_pa_s;
  auto g = [&](const ProportioningTrial& t) {
    return std::log(t.plastic_viscosity_without_fibres_pa_s / target);
  };

  double c = std::clamp(in_.cement_kg_m3, in_.min_cement_kg_m3, in_.max_cement_kg_m3);
  double c_prev = 0, g_prev = 0;
  for (int k = 1; k <= in_.max_trials; ++k) {
    res.trials.push_back(trial(c, k));
    res.iterations = k;
    const ProportioningTrial& t = res.trials.back();
    if (t.within_tolerance) {
      res.converged = true;
      res.info = "converged: eta_NF within " + formatNumber(in_.tolerance * 100) +
                 " % of the target after " + std::to_string(k) + " trial(s)";
      break;
    }
    const double gk = g(t);
    double step;
    if (k == 1) {
      step = gk > 0 ? -in_.first_cement_step_kg : in_.first_cement_step_kg;
    } else {
      const double dg = gk - g_prev;
      if (std::abs(dg) < 1e-12) {
        res.info = "not converged: eta_NF does not respond to the cement content (trial " +
                   std::to_string(k) + ")";
        break;
      }
      step = -gk * (c - c_prev) / dg;  // secant on ln(eta_NF/target)
    }
    step = std::clamp(step, -in_.max_cement_step_kg, in_.max_cement_step_kg);
    const double c_next = std::clamp(c + step, in_.min_cement_kg_m3, in_.max_cement_kg_m3);
    if (c_next == c) {
      res.info = "not converged: the cement content is at its limit " + formatNumber(c) +
                 " kg/m3 with eta_NF " + formatNumber(t.error_pct) + " % from the target";
      break;
    }
    c_prev = c;
    g_prev = gk;
    c = c_next;
  }
  if (!res.converged && res.info.empty())
    res.info = "not converged after " + std::to_string(in_.max_trials) + " trials (eta_NF " +
               formatNumber(res.trials.back().error_pct) + " % from the target)";
  const ProportioningTrial& last = res.trials.back();
  res.unscaled_volume_m3 = last.volume_m3;
  res.recipe = scaledToUnitVolume(last.recipe, last.volume_m3);
  const ViscosityResult v = estimateViscosity(res.recipe, checkOptions());
  res.recipe_viscosity_without_fibres_pa_s = v.plastic_viscosity_without_fibres_pa_s;
  res.recipe_viscosity_pa_s = v.plastic_viscosity_pa_s;
  // Step 10.
  const double density = computeRecipeSummary(res.recipe).fresh_density_kg_m3;
  res.predicted =
      in_.surrogate
          ? in_.surrogate->predict(res.recipe_viscosity_pa_s, density, in_.yield_stress_pa)
          : Surrogate_Monotone1D(in_.correlation ? *in_.correlation : thesisMix4Table())
                .predict(res.recipe_viscosity_pa_s, density, in_.yield_stress_pa);
  return res;
}

ProportioningResult proportionToViscosity(const ProportioningInput& input,
                                          const MaterialLibrary& materials) {
  return Proportioning_DeebKarihaloo2013(input, materials).run();
}

}  // namespace sccmix::core

#include "Viscosity.h"

#include <algorithm>
#include <map>

#include "Errors.h"

namespace sccmix::core {

std::vector<PhaseVolume> solidPhases(const Recipe& recipe, const std::vector<std::string>& order) {
  // Group the solid constituents into phases (size fractions share one).
  std::map<std::string, std::pair<int, double>> phases;  // phase -> (order, volume)
  for (const auto& c : recipe.constituents) {
    if (!isSolidPhaseKind(c.kind)) continue;
    auto& p = phases[c.phase];
    p.first = c.phase_order;
    p.second += c.volumeM3();
  }
  std::vector<PhaseVolume> out;
  if (order.empty()) {
    std::vector<std::pair<int, std::string>> sorted;
    for (const auto& [name, p] : phases) sorted.push_back({p.first, name});
    std::sort(sorted.begin(), sorted.end());
    for (const auto& [ord, name] : sorted)
      if (phases[name].second > 0) out.push_back({name, phases[name].second});
    return out;
  }
  std::map<std::string, bool> used;
  for (const auto& name : order) {
    auto it = phases.find(name);
    if (it == phases.end()) {
      std::string known;
      for (const auto& [n, p] : phases) known += (known.empty() ? "" : ", ") + n;
      throw InputError("order", "\"" + name + "\"",
                       "not a solid phase of this recipe; its phases: " + known);
    }
    if (used[name]) throw InputError("order", "\"" + name + "\"", "phase listed twice");
    used[name] = true;
    if (it->second.second > 0) out.push_back({name, it->second.second});
  }
  for (const auto& [name, p] : phases)
    if (!used[name] && p.second > 0)
      throw InputError("order", "missing \"" + name + "\"",
                       "the order must list every solid phase of the recipe");
  return out;
}

PasteComposition pasteOf(const Recipe& recipe) {
  PasteComposition p;
  double vc = 0, vw = 0, vsp = 0, vvma = 0;
  for (const auto& c : recipe.constituents) {
    if (c.kind == MaterialKind::Binder) {
      p.cement_kg_m3 += c.mass_kg_m3;
      vc += c.volumeM3();
    } else if (c.kind == MaterialKind::Water) {
      p.water_kg_m3 += c.mass_kg_m3;
      vw += c.volumeM3();
    } else if (c.kind == MaterialKind::Admixture) {
      if (c.material == "superplasticiser") {
        p.superplasticiser_kg_m3 += c.mass_kg_m3;
        vsp += c.volumeM3();
      } else {
        p.vma_kg_m3 += c.mass_kg_m3;
        vvma += c.volumeM3();
      }
    }
  }
  // Effective densities, so that cementFraction() uses the recipe's own volumes.
  if (vc > 0) p.cement_density_kg_m3 = p.cement_kg_m3 / vc;
  if (vw > 0) p.water_density_kg_m3 = p.water_kg_m3 / vw;
  if (vsp > 0) p.superplasticiser_density_kg_m3 = p.superplasticiser_kg_m3 / vsp;
  if (vvma > 0) p.vma_density_kg_m3 = p.vma_kg_m3 / vvma;
  return p;
}

ViscosityResult estimateViscosity(const Recipe& recipe, const ViscosityOptions& options) {
  validateRecipe(recipe, VolumeTolerance{1.0, 1.0});  // amounts only; volume is the summary's job
  ViscosityResult r;
  for (const auto& c : recipe.constituents)
    if (c.kind == MaterialKind::Binder || c.kind == MaterialKind::Water ||
        c.kind == MaterialKind::Admixture)
      r.paste_volume_m3 += c.volumeM3();

  if (options.paste_viscosity_pa_s) {
    if (!(*options.paste_viscosity_pa_s > 0))
      throw InputError("--paste-viscosity", formatNumber(*options.paste_viscosity_pa_s),
                       "must be > 0 Pa s");
    r.paste_viscosity_pa_s = *options.paste_viscosity_pa_s;
    r.paste_viscosity_source = "option";
  } else if (recipe.paste_viscosity_pa_s) {
    r.paste_viscosity_pa_s = *recipe.paste_viscosity_pa_s;
    r.paste_viscosity_source = "recipe";
  } else if (options.paste_model) {
    const PasteEstimate e = options.paste_model->estimate(pasteOf(recipe));
    if (!e.applies)
      throw InputError("paste_viscosity_pa_s", "missing",
                       "the recipe gives no paste viscosity and the paste model \"" +
                           options.paste_model->name() + "\" does not apply: " + e.reason +
                           "; give --paste-viscosity");
    r.paste_viscosity_pa_s = e.viscosity_pa_s;
    r.paste_viscosity_source = "model:" + options.paste_model->name();
  } else {
    throw InputError("paste_viscosity_pa_s", "missing",
                     "the recipe gives no paste viscosity and no paste model is selected; "
                     "give --paste-viscosity");
  }

  const Viscosity_GhanbariKarihaloo2009 model(options.suspension);
  r.steps = model.stepwise(
      r.paste_volume_m3, r.paste_viscosity_pa_s,
      solidPhases(recipe, options.order.empty() ? recipe.viscosity_order : options.order));
  r.plastic_viscosity_without_fibres_pa_s =
      r.steps.empty() ? r.paste_viscosity_pa_s : r.steps.back().viscosity_pa_s;
  r.plastic_viscosity_pa_s = r.plastic_viscosity_without_fibres_pa_s;
  if (recipe.fibres && recipe.fibres->volume_fraction > 0) {
    const auto& f = *recipe.fibres;
    const double factor =
        Viscosity_GhanbariKarihaloo2009::fibreFactor(f.volume_fraction, f.aspectRatio());
    r.plastic_viscosity_pa_s *= factor;
    r.steps.push_back({"fibres", f.volume_fraction, f.volume_fraction, factor, "fibres_rods",
                       r.plastic_viscosity_pa_s});
  }
  return r;
}

}  // namespace sccmix::core

#include "Recipe.h"

#include <cmath>

#include "Errors.h"

namespace sccmix::core {

double Recipe::massOfKind(MaterialKind kind) const {
  double m = 0;
  for (const auto& c : constituents)
    if (c.kind == kind) m += c.mass_kg_m3;
  return m;
}

double Recipe::massOfMaterial(const std::string& material) const {
  double m = 0;
  for (const auto& c : constituents)
    if (c.material == material) m += c.mass_kg_m3;
  return m;
}

int Recipe::indexOf(const std::string& constituent) const {
  for (size_t i = 0; i < constituents.size(); ++i)
    if (constituents[i].name == constituent) return static_cast<int>(i);
  return -1;
}

namespace {
double totalVolume(const Recipe& r) {
  double v = r.air_content;
  for (const auto& c : r.constituents) v += c.volumeM3();
  if (r.fibres) v += r.fibres->volume_fraction;
  return v;
}
}  // namespace

std::vector<std::string> validateRecipe(const Recipe& r, const VolumeTolerance& tol) {
  std::vector<std::string> warnings;
  if (r.constituents.empty())
    throw InputError("kg_per_m3", "{}", "a recipe needs at least one constituent");
  for (const auto& c : r.constituents) {
    const std::string field = "kg_per_m3." + c.name;
    if (!std::isfinite(c.mass_kg_m3) || c.mass_kg_m3 < 0)
      throw InputError(field, formatNumber(c.mass_kg_m3), "must be a number >= 0 kg/m3");
    if (!(c.density_kg_m3 > 0 && c.density_kg_m3 <= PhysicalLimits::max_density_kg_m3))
      throw InputError(
          "density of " + c.name, formatNumber(c.density_kg_m3),
          "must be > 0 and at most " + formatNumber(PhysicalLimits::max_density_kg_m3) + " kg/m3");
  }
  if (r.massOfKind(MaterialKind::Water) <= 0)
    throw InputError("kg_per_m3.water", formatNumber(r.massOfKind(MaterialKind::Water)),
                     "a concrete needs water > 0 kg/m3");
  if (r.massOfKind(MaterialKind::Binder) <= 0)
    throw InputError("kg_per_m3.cement", formatNumber(r.massOfKind(MaterialKind::Binder)),
                     "a concrete needs cement > 0 kg/m3");
  if (r.fibres) {
    const auto& f = *r.fibres;
    if (!(f.volume_fraction >= 0 && f.volume_fraction < 0.2))
      throw InputError("fibres.volume_fraction", formatNumber(f.volume_fraction),
                       "must be in [0, 0.2)");
    if (!(f.length_m > 0))
      throw InputError("fibres.length_mm", formatNumber(f.length_m * 1e3), "must be > 0 mm");
    if (!(f.diameter_m > 0))
      throw InputError("fibres.diameter_mm", formatNumber(f.diameter_m * 1e3), "must be > 0 mm");
    if (!(f.aspectRatio() > 1 && f.aspectRatio() <= PhysicalLimits::max_fibre_aspect_ratio))
      throw InputError("fibres.length_mm / fibres.diameter_mm", formatNumber(f.aspectRatio()),
                       "aspect ratio must be > 1 (the slender-rod law [4.5]) and at most " +
                           formatNumber(PhysicalLimits::max_fibre_aspect_ratio));
    if (!(f.density_kg_m3 > 0 && f.density_kg_m3 <= PhysicalLimits::max_density_kg_m3))
      throw InputError(
          "fibres.density_kg_m3", formatNumber(f.density_kg_m3),
          "must be > 0 and at most " + formatNumber(PhysicalLimits::max_density_kg_m3) + " kg/m3");
  }
  if (!(r.air_content >= 0 && r.air_content < 0.2))
    throw InputError("air_content", formatNumber(r.air_content),
                     "volume fraction must be in [0, 0.2)");
  if (r.paste_viscosity_pa_s &&
      !(*r.paste_viscosity_pa_s > 0 &&
        *r.paste_viscosity_pa_s <= PhysicalLimits::max_paste_viscosity_pa_s))
    throw InputError("paste_viscosity_pa_s", formatNumber(*r.paste_viscosity_pa_s),
                     "must be > 0 and at most " +
                         formatNumber(PhysicalLimits::max_paste_viscosity_pa_s) + " Pa s");
  if (r.yield_stress_pa && !(*r.yield_stress_pa >= 0))
    throw InputError("yield_stress_pa", formatNumber(*r.yield_stress_pa), "must be >= 0 Pa");

  const double v = totalVolume(r);
  const double dev = std::abs(v - 1.0);
  if (dev > tol.error_fraction)
    throw InputError("total volume", formatNumber(v) + " m3",
                     "must be within " + formatNumber(tol.error_fraction * 100) +
                         " % of 1 m3 (a recipe is per m3 of concrete)");
  if (dev > tol.warn_fraction)
    warnings.push_back("total volume is " + formatNumber(v) + " m3, " +
                       formatNumber((v - 1.0) * 100) + " % from 1 m3 (warning beyond " +
                       formatNumber(tol.warn_fraction * 100) + " %)");
  return warnings;
}

RecipeSummary computeRecipeSummary(const Recipe& r, const VolumeTolerance& tol) {
  RecipeSummary s;
  s.warnings = validateRecipe(r, tol);
  for (const auto& c : r.constituents) {
    s.volumes.push_back({c.name, c.mass_kg_m3, c.volumeM3()});
    s.total_mass_kg += c.mass_kg_m3;
    switch (c.kind) {
      case MaterialKind::FineAggregate:
      case MaterialKind::CoarseAggregate:
        s.solids_volume_m3 += c.volumeM3();
        break;
      case MaterialKind::Fibre:
        break;
      default:
        s.paste_volume_m3 += c.volumeM3();
    }
  }
  if (r.fibres) {
    s.volumes.push_back({"steel_fibre", r.fibres->massKgPerM3(), r.fibres->volume_fraction});
    s.total_mass_kg += r.fibres->massKgPerM3();
  }
  if (r.air_content > 0) s.volumes.push_back({"air", 0.0, r.air_content});
  for (const auto& v : s.volumes) s.total_volume_m3 += v.volume_m3;

  s.cement_kg_m3 = r.massOfKind(MaterialKind::Binder);
  s.binder_kg_m3 = s.cement_kg_m3 + r.massOfKind(MaterialKind::Crm);
  s.water_kg_m3 = r.massOfKind(MaterialKind::Water);
  s.superplasticiser_kg_m3 = r.massOfMaterial("superplasticiser");
  s.water_to_binder = s.water_kg_m3 / s.binder_kg_m3;
  s.water_to_cement = s.water_kg_m3 / s.cement_kg_m3;
  s.superplasticiser_to_water = s.superplasticiser_kg_m3 / s.water_kg_m3;
  s.paste_to_solids = s.solids_volume_m3 > 0 ? s.paste_volume_m3 / s.solids_volume_m3 : 0.0;
  s.fresh_density_kg_m3 = s.total_mass_kg / s.total_volume_m3;
  return s;
}

}  // namespace sccmix::core

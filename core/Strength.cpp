#include "Strength.h"

#include <cmath>

#include "Errors.h"
#include "Strength_Bolomey1935.h"
#include "Strength_Feret1892.h"

namespace sccmix::core {

StrengthComposition strengthCompositionOf(const Recipe& r) {
  StrengthComposition c;
  for (const auto& k : r.constituents) {
    if (k.kind == MaterialKind::Binder) {
      c.cement_kg_m3 += k.mass_kg_m3;
      c.cement_volume_m3 += k.volumeM3();
    } else if (k.kind == MaterialKind::Crm) {
      auto it = c.additions.begin();
      while (it != c.additions.end() && it->material != k.material) ++it;
      if (it == c.additions.end()) it = c.additions.insert(it, {k.material, 0, 0});
      it->mass_kg_m3 += k.mass_kg_m3;
      it->volume_m3 += k.volumeM3();
    } else if (k.kind == MaterialKind::Water) {
      c.water_kg_m3 += k.mass_kg_m3;
      c.water_volume_m3 += k.volumeM3();
    }
  }
  c.air_volume_m3 = r.air_content;
  c.fibres_volume_fraction = r.fibres ? r.fibres->volume_fraction : 0.0;
  return c;
}

std::unique_ptr<StrengthModel> makeStrengthModel(const std::string& id) {
  if (id == "feret1892") return std::make_unique<Strength_Feret1892>();
  if (id == "bolomey1935") return std::make_unique<Strength_Bolomey1935>();
  throw InputError("strength model", "\"" + id + "\"", "unknown; known: feret1892, bolomey1935");
}

std::vector<std::string> strengthModelIds() {
  return {"feret1892", "bolomey1935"};
}

std::optional<size_t> efficiencyIndex(const std::vector<StrengthParameter>& params,
                                      const std::string& material) {
  const std::string name = "k_" + material;
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) return i;
  return std::nullopt;
}

std::vector<double> CalibratedStrengthModel::values() const {
  std::vector<double> v;
  for (const auto& p : parameters) v.push_back(p.value);
  return v;
}

const CalibratedStrengthModel& StrengthModels::get(const std::string& id) const {
  const std::string want = id.empty() ? default_model : id;
  for (const auto& m : models)
    if (m.model && m.model->id() == want) return m;
  std::string known;
  for (const auto& m : models) known += (known.empty() ? "" : ", ") + m.model->id();
  throw InputError("strength model", "\"" + want + "\"",
                   "not in the strength model file; known: " + known);
}

double predictionUncertaintyMpa(const CalibratedStrengthModel& m, const StrengthComposition& c) {
  std::vector<double> g;
  m.model->cubeStrengthMpa(c, m.values(), &g);
  const auto& names = m.fit.covariance_parameters;
  double var = m.fit.residual_sd_mpa * m.fit.residual_sd_mpa;
  for (size_t a = 0; a < names.size(); ++a)
    for (size_t b = 0; b < names.size(); ++b) {
      double ga = 0, gb = 0;
      for (size_t i = 0; i < m.parameters.size(); ++i) {
        if (m.parameters[i].name == names[a]) ga = g[i];
        if (m.parameters[i].name == names[b]) gb = g[i];
      }
      var += ga * m.fit.covariance[a][b] * gb;
    }
  return std::sqrt(std::max(0.0, var));
}

StrengthPrediction predictStrength(const CalibratedStrengthModel& m, const StrengthComposition& c,
                                   const std::vector<CompressiveClass>& classes,
                                   double margin_mpa) {
  StrengthPrediction p;
  p.model = m.model->id();
  p.margin_mpa = margin_mpa;
  p.cube_strength_mpa = m.model->cubeStrengthMpa(c, m.values());
  p.cube_strength_uncertainty_mpa = predictionUncertaintyMpa(m, c);
  p.characteristic_cube_strength_mpa = p.cube_strength_mpa - margin_mpa;
  p.characteristic_cylinder_strength_mpa =
      cylinderFromCubeMpa(classes, p.characteristic_cube_strength_mpa);
  p.cylinder_strength_mpa = p.characteristic_cylinder_strength_mpa + margin_mpa;
  p.cylinder_strength_uncertainty_mpa =
      p.cube_strength_uncertainty_mpa *
      cylinderPerCube(classes, p.characteristic_cube_strength_mpa);
  p.strength_class = compressiveClassMet(classes, p.characteristic_cube_strength_mpa,
                                         p.characteristic_cylinder_strength_mpa);
  p.extrapolated = m.fit.max_cube_strength_mpa > m.fit.min_cube_strength_mpa &&
                   (p.cube_strength_mpa < m.fit.min_cube_strength_mpa ||
                    p.cube_strength_mpa > m.fit.max_cube_strength_mpa);
  for (const auto& a : c.additions)
    if (!efficiencyIndex(m.parameters, a.material))
      p.notes.push_back(a.material + " is not counted as binder (the model has no k_" + a.material +
                        ")");
  if (c.fibres_volume_fraction > 0)
    p.notes.push_back("fibres are not counted: the model predicts the plain matrix");
  return p;
}

StrengthPrediction predictStrength(const StrengthModels& models, const Recipe& recipe,
                                   const std::string& model_id) {
  return predictStrength(models.get(model_id), strengthCompositionOf(recipe), models.classes,
                         models.margin_mpa);
}

}  // namespace sccmix::core

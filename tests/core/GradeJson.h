#pragma once
// Test-side reader of data/grades.json into core::Grade (core reads no
// files; the app has its own reader). Also a reference for the format
// documented in core/Grades.h.
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Grades.h"

namespace testmix {

inline std::vector<core::Grade> gradesFromJson(const nlohmann::json& j) {
  std::vector<core::Grade> out;
  for (const auto& jg : j.at("grades")) {
    core::Grade g;
    g.id = jg.at("id").get<std::string>();
    g.aliases = jg.value("aliases", std::vector<std::string>{});
    g.cube_strength_mpa = jg.at("cube_strength_mpa").get<double>();
    if (jg.contains("strength_class")) g.strength_class = jg["strength_class"].get<std::string>();
    g.fibres_volume_fraction = jg.value("fibres_volume_fraction", 0.0);
    g.fibre_length_m = jg.value("fibre_length_mm", 30.0) * 1e-3;
    g.fibre_diameter_m = jg.value("fibre_diameter_mm", 0.55) * 1e-3;
    g.binder = jg.at("binder").get<std::vector<std::string>>();
    g.water_to_binder = jg.at("water_to_binder").get<double>();
    g.superplasticiser_to_water = jg.at("superplasticiser_to_water").get<double>();
    g.reference_mix = jg.at("reference_mix").get<std::string>();
    g.paste_to_solids = jg.at("paste_to_solids").get<double>();
    g.target_viscosity_pa_s = jg.at("target_viscosity_pa_s").get<double>();
    if (jg.contains("target_viscosity_with_fibres_pa_s"))
      g.target_viscosity_with_fibres_pa_s = jg["target_viscosity_with_fibres_pa_s"].get<double>();
    g.target_reason = jg.at("target_reason").get<std::string>();
    g.solid_phases = jg.at("solid_phases").get<std::vector<std::string>>();
    for (const auto& [name, b] : jg.at("bounds_kg_m3").items())
      g.bounds[name] = {b.at(0).get<double>(), b.at(1).get<double>()};
    out.push_back(std::move(g));
  }
  return out;
}

inline std::vector<core::Grade> dataGrades() {
  std::ifstream in(std::string(SCCMIX_DATA_DIR) + "/grades.json");
  if (!in) throw std::runtime_error("cannot open data/grades.json");
  return gradesFromJson(nlohmann::json::parse(in));
}

}  // namespace testmix

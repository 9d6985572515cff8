#include "RecipeFile.h"

#include <cmath>
#include <filesystem>
#include <regex>

#include "JsonFile.h"
#include "core/Errors.h"

namespace sccmix::app {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

namespace {

double number(const json& v, const std::string& field, const std::string& unit) {
  if (!v.is_number())
    throw InputError(field, v.dump(), "must be a number" + (unit.empty() ? "" : " (" + unit + ")"));
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(field, v.dump(), "must be finite");
  return d;
}

std::string optionalString(const json& j, const std::string& key, const std::string& fallback) {
  if (!j.contains(key) || j.at(key).is_null()) return fallback;
  if (!j.at(key).is_string()) throw InputError(key, j.at(key).dump(), "must be a string");
  return j.at(key).get<std::string>();
}

std::optional<double> optionalNumber(const json& j, const std::string& key,
                                     const std::string& unit) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return number(j.at(key), key, unit);
}

}  // namespace

LoadedRecipe parseRecipe(const json& j, const core::MaterialLibrary& materials,
                         const std::string& source) {
  LoadedRecipe out;
  out.source = source;
  out.original = j;
  core::Recipe& r = out.recipe;
  if (!j.is_object()) throw InputError("recipe", j.type_name(), "must be a JSON object");
  if (j.contains("schema") && j.at("schema") != kRecipeSchema)
    throw InputError("schema", j.at("schema").dump(),
                     std::string("this sccmix reads \"") + kRecipeSchema + "\"");
  r.id = optionalString(j, "id", source == "-" ? "stdin" : fs::path(source).stem().string());
  r.name = optionalString(j, "name", r.id);
  if (!j.contains("kg_per_m3") || !j.at("kg_per_m3").is_object())
    throw InputError("kg_per_m3", j.contains("kg_per_m3") ? j.at("kg_per_m3").dump() : "missing",
                     "an object of constituent masses in kg/m3");

  json densities = j.contains("densities_kg_m3") ? j.at("densities_kg_m3") : json::object();
  if (!densities.is_object())
    throw InputError("densities_kg_m3", densities.dump(), "must be an object");

  for (const auto& [name, value] : j.at("kg_per_m3").items()) {
    const std::string field = "kg_per_m3." + name;
    const core::Material& m = materials.get(name, field);
    if (m.kind == core::MaterialKind::Fibre)
      throw InputError(field, value.dump(),
                       "give fibres under \"fibres\" {volume_fraction, length_mm, diameter_mm}");
    const double mass = number(value, field, "kg/m3");
    if (mass < 0) throw InputError(field, value.dump(), "must be >= 0 kg/m3");
    double density = m.density_kg_m3;
    if (densities.contains(name))
      density = number(densities.at(name), "densities_kg_m3." + name, "kg/m3");
    else if (densities.contains(m.name))
      density = number(densities.at(m.name), "densities_kg_m3." + m.name, "kg/m3");
    if (!(density > 0))
      throw InputError("densities_kg_m3." + name, core::formatNumber(density), "must be > 0 kg/m3");
    r.constituents.push_back({name, m.name, m.kind, m.phase, m.phase_order, mass, density});
  }
  for (const auto& [name, value] : densities.items())
    if (!materials.find(name)) materials.get(name, "densities_kg_m3." + name);  // unknown: throws

  // SP given as a ratio to water (the thesis's tables) becomes a mass.
  if (j.contains("superplasticiser_to_water") && !j.at("superplasticiser_to_water").is_null()) {
    const double s = number(j.at("superplasticiser_to_water"), "superplasticiser_to_water", "");
    if (s < 0 || s > 1)
      throw InputError("superplasticiser_to_water", core::formatNumber(s), "must be in [0, 1]");
    const double water = r.massOfKind(core::MaterialKind::Water);
    const double sp = s * water;
    const int idx = r.indexOf("superplasticiser");
    if (idx >= 0) {
      const double given = r.constituents[idx].mass_kg_m3;
      if (std::abs(given - sp) > 0.01 * std::max(sp, 1e-9))
        out.warnings.push_back("superplasticiser is given both as " + core::formatNumber(given) +
                               " kg/m3 and as superplasticiser_to_water " + core::formatNumber(s) +
                               " (= " + core::formatNumber(sp) + " kg/m3); using the mass");
    } else if (sp > 0) {
      const core::Material& m = materials.get("superplasticiser", "superplasticiser_to_water");
      double density = densities.contains("superplasticiser")
                           ? number(densities.at("superplasticiser"),
                                    "densities_kg_m3.superplasticiser", "kg/m3")
                           : m.density_kg_m3;
      r.constituents.push_back(
          {"superplasticiser", m.name, m.kind, m.phase, m.phase_order, sp, density});
    }
  }

  if (j.contains("fibres") && !j.at("fibres").is_null()) {
    const json& f = j.at("fibres");
    if (!f.is_object())
      throw InputError("fibres", f.dump(),
                       "must be an object {volume_fraction, length_mm, diameter_mm}");
    core::Fibres fib;
    for (const char* key : {"volume_fraction", "length_mm", "diameter_mm"})
      if (!f.contains(key))
        throw InputError(std::string("fibres.") + key, "missing", "required number");
    fib.volume_fraction = number(f.at("volume_fraction"), "fibres.volume_fraction", "");
    fib.length_m = number(f.at("length_mm"), "fibres.length_mm", "mm") * 1e-3;
    fib.diameter_m = number(f.at("diameter_mm"), "fibres.diameter_mm", "mm") * 1e-3;
    const core::Material* steel = materials.find("steel_fibre");
    fib.density_kg_m3 = f.contains("density_kg_m3")
                            ? number(f.at("density_kg_m3"), "fibres.density_kg_m3", "kg/m3")
                        : steel ? steel->density_kg_m3
                                : 7800.0;
    r.fibres = fib;
  }

  if (j.contains("viscosity_order") && !j.at("viscosity_order").is_null()) {
    const json& o = j.at("viscosity_order");
    if (!o.is_array())
      throw InputError("viscosity_order", o.dump(), "must be a list of solid phases, finest first");
    for (const auto& p : o) {
      if (!p.is_string())
        throw InputError("viscosity_order", p.dump(), "must be a list of phase names");
      r.viscosity_order.push_back(p.get<std::string>());
    }
  }
  r.paste_viscosity_pa_s = optionalNumber(j, "paste_viscosity_pa_s", "Pa s");
  r.yield_stress_pa = optionalNumber(j, "yield_stress_pa", "Pa");
  r.cube_strength_mpa = optionalNumber(j, "cube_strength_mpa", "MPa");
  if (auto air = optionalNumber(j, "air_content", "volume fraction")) {
    if (*air >= 1.0)
      throw InputError("air_content", core::formatNumber(*air),
                       "is a volume fraction in [0, 0.2), e.g. 0.02 for 2 %");
    r.air_content = *air;
  }
  const auto more = core::validateRecipe(r);
  out.warnings.insert(out.warnings.end(), more.begin(), more.end());
  return out;
}

std::string resolveRecipePath(const std::string& idOrPath, const AppContext& ctx) {
  std::error_code ec;
  // a file, standard input ("-"), or what a shell's <(...) gives (a pipe, /dev/fd/N)
  if (idOrPath == "-" || (fs::exists(idOrPath, ec) && !fs::is_directory(idOrPath, ec)))
    return idOrPath;
  if (fs::is_directory(idOrPath, ec))
    throw core::FileError("cannot open recipe " + idOrPath + ": is a directory");
  static const std::regex id_pattern("^[A-Za-z0-9_-]+$");
  if (std::regex_match(idOrPath, id_pattern)) {
    const fs::path p = fs::path(ctx.dataDir()) / "mixes" / (idOrPath + ".json");
    if (fs::is_regular_file(p, ec)) return p.string();
    std::string ids;
    for (const auto& id : referenceMixIds(ctx)) ids += (ids.empty() ? "" : ", ") + id;
    throw core::FileError("cannot open recipe " + idOrPath +
                          ": no such file, and not a reference mix id (" + ids + ")");
  }
  throw core::FileError("cannot open recipe " + idOrPath + ": no such file");
}

LoadedRecipe loadRecipeFile(const std::string& idOrPath, const AppContext& ctx) {
  const std::string path = resolveRecipePath(idOrPath, ctx);
  const json j = readJsonFile(path, "recipe");
  try {
    return parseRecipe(j, ctx.materials(), path);
  } catch (const InputError& e) {
    throw InputError("recipe " + path + ": " + e.field(), e.value(), e.limit());
  }
}

core::Recipe loadRecipe(const std::string& idOrPath, const AppContext& ctx) {
  return loadRecipeFile(idOrPath, ctx).recipe;
}

json recipeToJson(const core::Recipe& r) {
  json j;
  j["schema"] = kRecipeSchema;
  j["id"] = r.id;
  j["name"] = r.name;
  json kg = json::object();
  for (const auto& c : r.constituents) kg[c.name] = c.mass_kg_m3;
  j["kg_per_m3"] = kg;
  json dens = json::object();
  for (const auto& c : r.constituents) dens[c.name] = c.density_kg_m3;
  j["densities_kg_m3"] = dens;
  if (r.fibres) {
    j["fibres"] = {{"volume_fraction", r.fibres->volume_fraction},
                   {"length_mm", r.fibres->length_m * 1e3},
                   {"diameter_mm", r.fibres->diameter_m * 1e3},
                   {"density_kg_m3", r.fibres->density_kg_m3}};
  }
  if (!r.viscosity_order.empty()) j["viscosity_order"] = r.viscosity_order;
  if (r.paste_viscosity_pa_s) j["paste_viscosity_pa_s"] = *r.paste_viscosity_pa_s;
  if (r.yield_stress_pa) j["yield_stress_pa"] = *r.yield_stress_pa;
  if (r.air_content > 0) j["air_content"] = r.air_content;
  if (r.cube_strength_mpa) j["cube_strength_mpa"] = *r.cube_strength_mpa;
  return j;
}

std::vector<std::string> referenceMixIds(const AppContext& ctx) {
  std::vector<std::string> ids;
  std::error_code ec;
  const fs::path dir = fs::path(ctx.dataDir()) / "mixes";
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") ids.push_back(e.path().stem().string());
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace sccmix::app

#include "DataFiles.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include "JsonFile.h"
#include "core/Errors.h"

namespace sccmix::app {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

namespace {

double num(const json& obj, const std::string& key, const std::string& field,
           std::optional<double> fallback = {}) {
  if (!obj.contains(key) || obj.at(key).is_null()) {
    if (fallback) return *fallback;
    throw InputError(field + "." + key, "missing", "required number");
  }
  const json& v = obj.at(key);
  if (!v.is_number()) throw InputError(field + "." + key, v.dump(), "must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(field + "." + key, v.dump(), "must be finite");
  return d;
}

std::string str(const json& obj, const std::string& key, const std::string& field, bool required) {
  if (!obj.contains(key) || obj.at(key).is_null()) {
    if (required) throw InputError(field + "." + key, "missing", "required string");
    return {};
  }
  if (!obj.at(key).is_string())
    throw InputError(field + "." + key, obj.at(key).dump(), "must be a string");
  return obj.at(key).get<std::string>();
}

std::vector<std::string> strings(const json& obj, const std::string& key,
                                 const std::string& field) {
  std::vector<std::string> out;
  if (!obj.contains(key)) return out;
  const json& a = obj.at(key);
  if (!a.is_array()) throw InputError(field + "." + key, a.dump(), "must be an array of strings");
  for (const auto& s : a) {
    if (!s.is_string()) throw InputError(field + "." + key, s.dump(), "must be a string");
    out.push_back(s.get<std::string>());
  }
  return out;
}

std::vector<double> numbers(const json& obj, const std::string& key, const std::string& field) {
  std::vector<double> out;
  if (!obj.contains(key) || obj.at(key).is_null()) return out;
  const json& a = obj.at(key);
  if (!a.is_array()) throw InputError(field + "." + key, a.dump(), "must be an array of numbers");
  for (const auto& v : a) {
    if (!v.is_number()) throw InputError(field + "." + key, v.dump(), "must be a number");
    out.push_back(v.get<double>());
  }
  return out;
}

/// Re-raises an InputError with the file in front of the field.
template <class F>
auto inFile(const std::string& source, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.field(), e.value(), e.limit());
  }
}

}  // namespace

std::vector<core::Grade> gradesFromJson(const json& j, const std::string& source,
                                        const core::MaterialLibrary& materials) {
  return inFile(source, [&] {
    if (!j.is_object() || !j.contains("grades") || !j.at("grades").is_array())
      throw InputError("grades",
                       j.contains("grades") ? j.at("grades").dump().substr(0, 40) : "missing",
                       "an array of grades");
    std::vector<core::Grade> out;
    for (const auto& g : j.at("grades")) {
      const std::string id = g.is_object() && g.contains("id") && g.at("id").is_string()
                                 ? g.at("id").get<std::string>()
                                 : std::to_string(out.size());
      const std::string f = "grades[" + id + "]";
      if (!g.is_object()) throw InputError(f, g.dump(), "must be an object");
      core::Grade gr;
      gr.id = str(g, "id", f, true);
      gr.aliases = strings(g, "aliases", f);
      gr.cube_strength_mpa = num(g, "cube_strength_mpa", f);
      const std::string sc = str(g, "strength_class", f, false);
      if (!sc.empty()) gr.strength_class = sc;
      gr.fibres_volume_fraction = num(g, "fibres_volume_fraction", f, 0.0);
      gr.fibre_length_m = num(g, "fibre_length_mm", f, 30.0) * 1e-3;
      gr.fibre_diameter_m = num(g, "fibre_diameter_mm", f, 0.55) * 1e-3;
      const core::Material* steel = materials.find("steel_fibre");
      gr.fibre_density_kg_m3 =
          num(g, "fibre_density_kg_m3", f, steel ? steel->density_kg_m3 : 7800.0);
      gr.binder = strings(g, "binder", f);
      gr.water_to_binder = num(g, "water_to_binder", f);
      gr.superplasticiser_to_water = num(g, "superplasticiser_to_water", f);
      gr.reference_mix = str(g, "reference_mix", f, false);
      gr.paste_to_solids = num(g, "paste_to_solids", f);
      gr.target_viscosity_pa_s = num(g, "target_viscosity_pa_s", f);
      if (g.contains("target_viscosity_with_fibres_pa_s"))
        gr.target_viscosity_with_fibres_pa_s = num(g, "target_viscosity_with_fibres_pa_s", f);
      gr.target_reason = str(g, "target_reason", f, false);
      gr.solid_phases = strings(g, "solid_phases", f);
      if (g.contains("bounds_kg_m3")) {
        const json& b = g.at("bounds_kg_m3");
        if (!b.is_object())
          throw InputError(f + ".bounds_kg_m3", b.dump(), "must be an object of [min, max]");
        for (const auto& [name, mm] : b.items()) {
          if (!mm.is_array() || mm.size() != 2 || !mm[0].is_number() || !mm[1].is_number())
            throw InputError(f + ".bounds_kg_m3." + name, mm.dump(), "must be [min, max] in kg/m3");
          gr.bounds[name] = {mm[0].get<double>(), mm[1].get<double>()};
        }
      }
      core::validateGrade(gr, materials);
      out.push_back(std::move(gr));
    }
    return out;
  });
}

core::ClassRules classRulesFromJson(const json& j, const std::string& source) {
  return inFile(source, [&] {
    if (!j.is_object() || !j.contains("classes") || !j.at("classes").is_array())
      throw InputError("classes", "missing", "an array of classes");
    core::ClassRules rules;
    if (j.contains("rounding")) {
      if (!j.at("rounding").is_object())
        throw InputError("rounding", j.at("rounding").dump(), "must be an object");
      for (const auto& [fam, v] : j.at("rounding").items()) {
        if (!v.is_number()) throw InputError("rounding." + fam, v.dump(), "must be a number");
        rules.rounding[fam] = v.get<double>();
      }
    }
    int i = 0;
    for (const auto& c : j.at("classes")) {
      const std::string f = "classes[" + std::to_string(i++) + "]";
      if (!c.is_object()) throw InputError(f, c.dump(), "must be an object");
      core::ClassLimit l;
      l.name = str(c, "name", f, true);
      l.family = str(c, "family", f, true);
      l.quantity = str(c, "quantity", f, true);
      if (c.contains("min") && !c.at("min").is_null()) l.min = num(c, "min", f);
      if (c.contains("max") && !c.at("max").is_null()) l.max = num(c, "max", f);
      l.min_inclusive = c.value("min_inclusive", true);
      l.max_inclusive = c.value("max_inclusive", true);
      if (c.contains("bars") && !c.at("bars").is_null())
        l.bars = static_cast<int>(num(c, "bars", f));
      l.note = str(c, "note", f, false);
      rules.classes.push_back(std::move(l));
    }
    core::validateClassRules(rules);
    return rules;
  });
}

core::CorrelationTable correlationTableFromJson(const json& j, const std::string& source) {
  return inFile(source, [&] {
    if (!j.is_object()) throw InputError("table", j.type_name(), "must be a JSON object");
    core::CorrelationTable t;
    t.name = str(j, "name", "table", false);
    t.source = str(j, "source", "table", false);
    // One value (a table of one family) or one per row (several families).
    if (j.contains("density_kg_m3") && j.at("density_kg_m3").is_array())
      t.density_rows_kg_m3 = numbers(j, "density_kg_m3", "table");
    else
      t.density_kg_m3 = num(j, "density_kg_m3", "table", 0.0);
    if (j.contains("yield_stress_pa") && j.at("yield_stress_pa").is_array())
      t.yield_stress_rows_pa = numbers(j, "yield_stress_pa", "table");
    else
      t.yield_stress_pa = num(j, "yield_stress_pa", "table", 0.0);
    t.plastic_viscosity_pa_s = numbers(j, "plastic_viscosity_pa_s", "table");
    t.t500_s = numbers(j, "t500_s", "table");
    // The thesis's file says lbox_t200_s; accept the short names too.
    t.t200_s = numbers(j, j.contains("lbox_t200_s") ? "lbox_t200_s" : "t200_s", "table");
    t.t400_s = numbers(j, j.contains("lbox_t400_s") ? "lbox_t400_s" : "t400_s", "table");
    t.level_off_s =
        numbers(j, j.contains("lbox_level_off_s") ? "lbox_level_off_s" : "level_off_s", "table");
    if (j.contains("provenance") && j.at("provenance").is_object())
      t.engine_version = str(j.at("provenance"), "engine_version", "table: provenance", false);
    core::validateCorrelationTable(t);
    return t;
  });
}

const std::vector<core::Grade>& loadGrades(const AppContext& ctx) {
  static std::map<std::string, std::unique_ptr<std::vector<core::Grade>>> cache;
  auto& slot = cache[ctx.dataDir()];
  if (!slot) {
    const std::string path = (fs::path(ctx.dataDir()) / "grades.json").string();
    slot = std::make_unique<std::vector<core::Grade>>(
        gradesFromJson(readJsonFile(path, "grade file"), path, ctx.materials()));
  }
  return *slot;
}

const core::ClassRules& loadClassRules(const AppContext& ctx) {
  static std::map<std::string, std::unique_ptr<core::ClassRules>> cache;
  auto& slot = cache[ctx.dataDir()];
  if (!slot) {
    const fs::path path = fs::path(ctx.dataDir()) / "classes.json";
    slot = std::make_unique<core::ClassRules>(
        fs::exists(path)
            ? classRulesFromJson(readJsonFile(path.string(), "class file"), path.string())
            : core::en206Classes());
  }
  return *slot;
}

core::CorrelationTable loadCorrelationTableFile(const std::string& path) {
  return correlationTableFromJson(readJsonFile(path, "correlation table"), path);
}

core::CorrelationTable correlationTableFromDb(const Database& db, const std::string& name) {
  const auto rec = name.empty() ? db.defaultCorrelationTable() : db.correlationTable(name);
  if (!rec)
    throw core::FileError("database " + db.path() + ": no correlation table " +
                          (name.empty() ? std::string("(default)") : name) +
                          "; import one with `sccmix db import FILE --kind table`");
  json j;
  try {
    j = json::parse(rec->json);
  } catch (const json::exception& e) {
    throw core::FileError("database " + db.path() + ": correlation table " + rec->name +
                          " is not valid JSON");
  }
  core::CorrelationTable t = correlationTableFromJson(j, db.path() + ": table:" + rec->name);
  if (t.name.empty()) t.name = rec->name;
  return t;
}

}  // namespace sccmix::app

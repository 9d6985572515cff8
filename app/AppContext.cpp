#include "AppContext.h"

#include <cstdlib>
#include <filesystem>

#include "JsonFile.h"
#include "core/Errors.h"

#ifndef SCCMIX_SOURCE_DATA_DIR
#define SCCMIX_SOURCE_DATA_DIR "data"
#endif
#ifndef SCCMIX_INSTALL_DATA_DIR
#define SCCMIX_INSTALL_DATA_DIR "/usr/local/share/sccmix/data"
#endif

namespace sccmix::app {

namespace fs = std::filesystem;

const std::string& AppContext::dataDir() const {
  if (!dataDir_.empty()) return dataDir_;
  std::string dir = options_.data_dir;
  if (dir.empty())
    if (const char* env = std::getenv("SCCMIX_DATA_DIR")) dir = env;
  if (dir.empty()) {
    dir = fs::exists(fs::path(SCCMIX_INSTALL_DATA_DIR) / "materials.json") ? SCCMIX_INSTALL_DATA_DIR
                                                                           : SCCMIX_SOURCE_DATA_DIR;
  }
  if (!fs::exists(fs::path(dir) / "materials.json"))
    throw core::FileError("cannot find data directory " + dir +
                          " (no materials.json there); give --data-dir");
  dataDir_ = dir;
  return dataDir_;
}

std::string AppContext::dbPath() const {
  if (!options_.db_path.empty()) return options_.db_path;
  if (const char* env = std::getenv("SCCMIX_DB")) return env;
  return "sccmix.db";
}

namespace {

double numberField(const nlohmann::json& obj, const std::string& key, const std::string& field,
                   double fallback, bool required) {
  if (!obj.contains(key)) {
    if (required) throw core::InputError(field, "missing", "required number");
    return fallback;
  }
  const auto& v = obj.at(key);
  if (!v.is_number()) throw core::InputError(field, v.dump(), "must be a number");
  return v.get<double>();
}

std::string stringField(const nlohmann::json& obj, const std::string& key, const std::string& field,
                        const std::string& fallback) {
  if (!obj.contains(key)) return fallback;
  const auto& v = obj.at(key);
  if (!v.is_string()) throw core::InputError(field, v.dump(), "must be a string");
  return v.get<std::string>();
}

}  // namespace

const core::MaterialLibrary& AppContext::materials() const {
  if (materials_) return *materials_;
  const std::string path = (fs::path(dataDir()) / "materials.json").string();
  const nlohmann::json j = readJsonFile(path, "material library");
  if (!j.contains("materials") || !j.at("materials").is_object())
    throw core::InputError(path + ": materials", "missing", "an object of materials");
  auto lib = std::make_unique<core::MaterialLibrary>();
  for (const auto& [name, m] : j.at("materials").items()) {
    const std::string field = path + ": materials." + name;
    if (!m.is_object()) throw core::InputError(field, m.dump(), "must be an object");
    core::Material mat;
    mat.name = name;
    const std::string kind = stringField(m, "kind", field + ".kind", "");
    const auto k = core::materialKindFromString(kind);
    if (!k) throw core::InputError(field + ".kind", "\"" + kind + "\"", "unknown material kind");
    mat.kind = *k;
    mat.phase =
        stringField(m, "phase", field + ".phase", core::isSolidPhaseKind(mat.kind) ? name : "");
    mat.phase_order =
        static_cast<int>(numberField(m, "phase_order", field + ".phase_order", 0, false));
    mat.density_kg_m3 = numberField(m, "density_kg_m3", field + ".density_kg_m3", 0, true);
    if (!(mat.density_kg_m3 > 0))
      throw core::InputError(field + ".density_kg_m3", core::formatNumber(mat.density_kg_m3),
                             "must be > 0");
    mat.price_eur_per_kg =
        numberField(m, "price_eur_per_kg", field + ".price_eur_per_kg", 0, false);
    mat.co2_kg_per_kg = numberField(m, "co2_kg_per_kg", field + ".co2_kg_per_kg", 0, false);
    if (m.contains("fractions") && !m.at("fractions").is_boolean())
      throw core::InputError(field + ".fractions", m.at("fractions").dump(),
                             "must be true or false");
    mat.fractions = m.contains("fractions") && m.at("fractions").get<bool>();
    lib->add(mat);
  }
  materials_ = std::move(lib);
  return *materials_;
}

const core::PasteViscosityModel* AppContext::pasteModel() const {
  if (pasteModelLoaded_) return pasteModel_.get();
  core::PasteModelParameters p;
  std::string name = "krieger_dougherty_sp";
  const fs::path path = fs::path(dataDir()) / "paste_model.json";
  if (fs::exists(path)) {
    const nlohmann::json j = readJsonFile(path.string(), "paste model");
    const std::string f = path.string() + ": ";
    if (!j.is_object())
      throw core::InputError(path.string(), j.type_name(), "must be a JSON object");
    name = stringField(j, "model", f + "model", name);
    p.reference_viscosity_pa_s =
        numberField(j, "reference_viscosity_pa_s", f + "reference_viscosity_pa_s",
                    p.reference_viscosity_pa_s, false);
    p.reference_cement_fraction =
        numberField(j, "reference_cement_fraction", f + "reference_cement_fraction",
                    p.reference_cement_fraction, false);
    p.reference_sp_to_water = numberField(j, "reference_sp_to_water", f + "reference_sp_to_water",
                                          p.reference_sp_to_water, false);
    p.intrinsic_viscosity = numberField(j, "intrinsic_viscosity", f + "intrinsic_viscosity",
                                        p.intrinsic_viscosity, false);
    p.max_packing = numberField(j, "max_packing", f + "max_packing", p.max_packing, false);
    p.sp_coefficient =
        numberField(j, "sp_coefficient", f + "sp_coefficient", p.sp_coefficient, false);
    p.min_cement_fraction = numberField(j, "min_cement_fraction", f + "min_cement_fraction",
                                        p.min_cement_fraction, false);
    p.max_cement_fraction = numberField(j, "max_cement_fraction", f + "max_cement_fraction",
                                        p.max_cement_fraction, false);
    p.max_sp_to_water =
        numberField(j, "max_sp_to_water", f + "max_sp_to_water", p.max_sp_to_water, false);
  }
  pasteModel_ = core::makePasteViscosityModel(name, p);
  pasteModelLoaded_ = true;
  return pasteModel_.get();
}

}  // namespace sccmix::app

#include "SimDefaults.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "JsonFile.h"
#include "core/Errors.h"

namespace sccmix::app {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

/// Sets a key's target from its value; `field` names the file and the key in messages.
using Setter = std::function<void(const Json& value, const std::string& field)>;

struct Key {
  const char* name;
  Setter set;
};

std::string shown(const Json& v) {
  const std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

double number(const Json& v, const std::string& field) {
  if (!v.is_number()) throw core::InputError(field, shown(v), "must be a number");
  return v.get<double>();
}

/// A number in the file's unit.
Setter plain(double& target) {
  return [&target](const Json& v, const std::string& field) { target = number(v, field); };
}

/// A number in mm (or mm/s) for a target in m (or m/s).
Setter milli(double& target) {
  return [&target](const Json& v, const std::string& field) { target = 1e-3 * number(v, field); };
}

Setter count(int& target) {
  return [&target](const Json& v, const std::string& field) {
    if (!v.is_number_integer()) throw core::InputError(field, shown(v), "must be an integer");
    target = v.get<int>();
  };
}

/// A key that sets two targets (a value both scenes take).
Setter both(Setter a, Setter b) {
  return [a, b](const Json& v, const std::string& field) {
    a(v, field);
    b(v, field);
  };
}

bool isNote(const std::string& key) {
  const std::string suffix = "_source";
  return (!key.empty() && key[0] == '_') ||
         (key.size() > suffix.size() &&
          key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0);
}

void applyKeys(const Json& object, const std::string& prefix, const std::vector<Key>& keys) {
  for (const auto& [name, value] : object.items()) {
    const std::string field = prefix + name;
    if (isNote(name)) {
      if (!value.is_string())
        throw core::InputError(field, shown(value), "a note must be a string");
      continue;
    }
    const auto key = std::find_if(keys.begin(), keys.end(),
                                  [&name = name](const Key& k) { return name == k.name; });
    if (key == keys.end()) throw core::InputError(field, shown(value), "unknown key");
    key->set(value, field);
  }
}

/// An object of keys (a section of the file).
Setter section(std::vector<Key> keys) {
  return [keys = std::move(keys)](const Json& v, const std::string& field) {
    if (!v.is_object()) throw core::InputError(field, shown(v), "must be an object");
    applyKeys(v, field + ".", keys);
  };
}

std::vector<Key> coneKeys(sccmix::sim::AbramsCone& c) {
  return {{"bottom_diameter_mm", milli(c.bottom_diameter_m)},
          {"top_diameter_mm", milli(c.top_diameter_m)},
          {"height_mm", milli(c.height_m)}};
}

std::vector<Key> jringKeys(JRingDefaults& j) {
  Setter limits = [&j](const Json& v, const std::string& field) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw core::InputError(field, shown(v), "must be two numbers");
    j.rating_limits_mm = {v[0].get<double>(), v[1].get<double>()};
  };
  return {{"bars", count(j.ring.bars)},
          {"bar_diameter_mm", plain(j.bar_diameter_mm)},
          {"ring_diameter_mm", milli(j.ring.diameter_m)},
          {"bar_height_mm", milli(j.ring.bar_height_m)},
          {"outside_offset_mm", milli(j.ring.outside_offset_m)},
          {"rating_limits_mm", limits}};
}

std::vector<Key> lboxKeys(sccmix::sim::LBoxParams& p) {
  Setter litres = [&p](const Json& v, const std::string& field) {
    p.fill_volume_m3 = 1e-6 * number(v, field) * 1e3;
  };
  return {{"particles", count(p.particles)},
          {"fill_volume_l", litres},
          {"leg_depth_mm", milli(p.leg_depth_m)},
          {"width_mm", milli(p.width_m)},
          {"leg_height_mm", milli(p.leg_height_m)},
          {"trough_length_mm", milli(p.trough_length_m)},
          {"opening_height_mm", milli(p.opening_height_m)},
          {"bars", count(p.bars)},
          {"bar_diameter_mm", milli(p.bar_diameter_m)},
          {"gate_speed_m_s", plain(p.gate_speed_m_s)},
          {"wall_friction_layer_mm", milli(p.wall_friction_layer_m)},
          {"max_time_s", plain(p.run.max_time_s)},
          {"level_speed_mm_s", milli(p.level_speed_m_s)},
          {"level_window_s", plain(p.level_window_s)},
          {"depth_region_length_mm", milli(p.depth_region_length_m)},
          {"depth_wall_margin_spacings", plain(p.depth_wall_margin_spacings)},
          {"late_time_step_max_s", plain(p.late_time_step_max_s)},
          {"late_a3", plain(p.late_a3)},
          {"late_isolated_neighbours", count(p.late_isolated_neighbours)},
          {"late_a1_isolated", plain(p.late_a1_isolated)}};
}

/// The file's top level: the material and wall friction of both scenes, the slump flow's
/// own keys, and the sections cone, jring and lbox.
std::vector<Key> topKeys(SimDefaults& d) {
  sccmix::sim::SlumpFlowParams& s = d.slump;
  return {{"yield_stress_pa",
           both(plain(s.solver.yield_stress_pa), plain(d.lbox.solver.yield_stress_pa))},
          {"wall_friction_n_s_m",
           both(plain(s.wall_friction_n_s_m), plain(d.lbox.wall_friction_n_s_m))},
          {"wall_friction_layer_mm", milli(s.wall_friction_layer_m)},
          {"particles", count(s.particles)},
          {"lift_speed_m_s", plain(s.lift_speed_m_s)},
          {"cone_removal_height_mm", milli(s.cone_removal_height_m)},
          {"cone", section(coneKeys(s.cone))},
          {"late_front_speed_mm_s", milli(s.late_front_speed_m_s)},
          {"late_time_step_max_s", plain(s.late_dt_max_s)},
          {"max_time_s", plain(s.run.max_time_s)},
          {"stop_front_speed_mm_s", milli(s.stop_front_speed_m_s)},
          {"stop_window_s", plain(s.stop_window_s)},
          {"jring", section(jringKeys(d.jring))},
          {"lbox", section(lboxKeys(d.lbox))}};
}

}  // namespace

SimDefaults readSimDefaults(const std::string& path) {
  SimDefaults d;
  if (!fs::exists(path)) return d;
  const Json j = readJsonFile(path, "simulation defaults");
  if (!j.is_object()) throw core::InputError(path, shown(j), "must be an object");
  applyKeys(j, path + ": ", topKeys(d));
  return d;
}

const SimDefaults& simDefaultsIn(const std::string& dataDir) {
  static std::map<std::string, std::unique_ptr<SimDefaults>> cache;
  auto& slot = cache[dataDir];
  if (!slot)
    slot = std::make_unique<SimDefaults>(
        readSimDefaults((fs::path(dataDir) / "sim" / "defaults.json").string()));
  return *slot;
}

const SimDefaults& loadSimDefaults(const AppContext& ctx) {
  return simDefaultsIn(ctx.dataDir());
}

const SimDefaults* simDefaultsForHelp() {
  try {
    const AppContext probe;  // no command line: $SCCMIX_DATA_DIR, else the built-in default
    return &simDefaultsIn(probe.dataDir());
  } catch (const std::exception&) {
    return nullptr;
  }
}

}  // namespace sccmix::app

#include "Grades.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "Errors.h"

namespace sccmix::core {

std::optional<Fibres> Grade::fibres() const {
  if (!(fibres_volume_fraction > 0)) return std::nullopt;
  return Fibres{fibres_volume_fraction, fibre_length_m, fibre_diameter_m, fibre_density_kg_m3};
}

const std::string& Grade::cement() const {
  static const std::string kCement = "cement";
  return binder.empty() ? kCement : binder.front();
}

void validateGrade(const Grade& g, const MaterialLibrary& lib) {
  const std::string f = "grades[" + g.id + "]";
  if (g.id.empty()) throw InputError("grades[].id", "\"\"", "a grade needs an id");
  auto positive = [&](const std::string& field, double v) {
    if (!(v > 0) || !std::isfinite(v))
      throw InputError(f + "." + field, formatNumber(v), "must be > 0");
  };
  positive("cube_strength_mpa", g.cube_strength_mpa);
  positive("water_to_binder", g.water_to_binder);
  positive("paste_to_solids", g.paste_to_solids);
  positive("target_viscosity_pa_s", g.target_viscosity_pa_s);
  if (!(g.superplasticiser_to_water >= 0))
    throw InputError(f + ".superplasticiser_to_water", formatNumber(g.superplasticiser_to_water),
                     "must be >= 0");
  if (!(g.fibres_volume_fraction >= 0 && g.fibres_volume_fraction < 0.2))
    throw InputError(f + ".fibres_volume_fraction", formatNumber(g.fibres_volume_fraction),
                     "must be in [0, 0.2)");
  if (g.fibres_volume_fraction > 0 &&
      !(g.fibre_length_m > g.fibre_diameter_m && g.fibre_diameter_m > 0))
    throw InputError(f + ".fibre_length_mm", formatNumber(g.fibre_length_m * 1e3),
                     "must exceed fibre_diameter_mm > 0");
  if (g.binder.empty()) throw InputError(f + ".binder", "[]", "name the cement first");
  const Material& c = lib.get(g.binder.front(), f + ".binder[0]");
  if (c.kind != MaterialKind::Binder)
    throw InputError(f + ".binder[0]", "\"" + c.name + "\"",
                     std::string("must be a cement (kind binder), is ") + toString(c.kind));
  for (size_t i = 1; i < g.binder.size(); ++i) {
    const Material& m = lib.get(g.binder[i], f + ".binder[" + std::to_string(i) + "]");
    if (m.kind != MaterialKind::Crm)
      throw InputError(f + ".binder[" + std::to_string(i) + "]", "\"" + m.name + "\"",
                       "must be a cement replacement (kind crm)");
    if (std::find(g.solid_phases.begin(), g.solid_phases.end(), g.binder[i]) ==
        g.solid_phases.end())
      throw InputError(f + ".solid_phases", "missing \"" + g.binder[i] + "\"",
                       "every cement replacement of the binder is a solid phase");
  }
  if (g.solid_phases.empty()) throw InputError(f + ".solid_phases", "[]", "name the solid phases");
  std::vector<std::string> vars = {g.binder.front()};
  for (size_t i = 0; i < g.solid_phases.size(); ++i) {
    const std::string& s = g.solid_phases[i];
    const Material& m = lib.get(s, f + ".solid_phases[" + std::to_string(i) + "]");
    if (!isSolidPhaseKind(m.kind))
      throw InputError(f + ".solid_phases[" + std::to_string(i) + "]", "\"" + s + "\"",
                       std::string("is a ") + toString(m.kind) + ", not a solid phase");
    if (std::count(g.solid_phases.begin(), g.solid_phases.end(), s) > 1)
      throw InputError(f + ".solid_phases", "\"" + s + "\"", "listed twice");
    vars.push_back(s);
  }
  for (const auto& v : vars) {
    auto it = g.bounds.find(v);
    if (it == g.bounds.end())
      throw InputError(f + ".bounds_kg_m3." + v, "missing", "give [min, max] in kg/m3");
    const auto& b = it->second;
    if (!(b.min_kg_m3 >= 0 && b.max_kg_m3 > 0 && b.min_kg_m3 <= b.max_kg_m3))
      throw InputError(f + ".bounds_kg_m3." + v,
                       "[" + formatNumber(b.min_kg_m3) + ", " + formatNumber(b.max_kg_m3) + "]",
                       "need 0 <= min <= max, max > 0");
  }
}

std::optional<double> cubeStrengthOfClass(const std::string& name) {
  // "C50/60", "c50/60", "C 50/60", "LC50/55" is not accepted (lightweight).
  std::string s;
  for (char ch : name)
    if (!std::isspace(static_cast<unsigned char>(ch))) s += ch;
  if (s.size() < 4 || (s[0] != 'C' && s[0] != 'c')) return std::nullopt;
  const auto slash = s.find('/');
  if (slash == std::string::npos || slash < 2 || slash + 1 >= s.size()) return std::nullopt;
  for (size_t i = 1; i < s.size(); ++i)
    if (i != slash && !std::isdigit(static_cast<unsigned char>(s[i]))) return std::nullopt;
  const double cyl = std::atof(s.substr(1, slash - 1).c_str());
  const double cube = std::atof(s.substr(slash + 1).c_str());
  if (!(cube > cyl)) return std::nullopt;
  return cube;
}

namespace {
std::string lower(std::string s) {
  for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}
}  // namespace

const Grade& findGrade(const std::vector<Grade>& grades, const std::string& query) {
  const std::string q = lower(trim(query));
  for (const auto& g : grades)
    if (lower(g.id) == q) return g;
  for (const auto& g : grades)
    for (const auto& a : g.aliases)
      if (lower(a) == q) return g;
  for (const auto& g : grades)
    if (g.strength_class && lower(*g.strength_class) == q) return g;

  std::optional<double> cube = cubeStrengthOfClass(q);
  bool fibres = false;
  if (!cube) {
    // "60", "60 mpa", "100f", "100 f", "100 fibres"
    size_t i = 0;
    while (i < q.size() && (std::isdigit(static_cast<unsigned char>(q[i])) || q[i] == '.')) ++i;
    if (i > 0) {
      std::string rest = trim(q.substr(i));
      if (rest == "mpa") rest.clear();
      if (rest == "f" || rest == "fibres" || rest == "fibers" || rest == "mpa f") {
        fibres = true;
        rest.clear();
      }
      if (rest.empty()) cube = std::atof(q.substr(0, i).c_str());
    }
  }
  if (cube) {
    const Grade* best = nullptr;
    for (const auto& g : grades) {
      if (std::abs(g.cube_strength_mpa - *cube) > 1e-9) continue;
      const bool gf = g.fibres_volume_fraction > 0;
      if (gf == fibres) return g;
      if (!best) best = &g;
    }
    // "160" finds the only 160 grade although it has fibres; "60f" finds no
    // fibre grade and falls back to 60 only if fibres were not asked for.
    if (best && !fibres) return *best;
  }
  std::string known;
  for (const auto& g : grades) {
    known += (known.empty() ? "" : ", ") + g.id;
    if (g.strength_class) known += " (" + *g.strength_class + ")";
  }
  throw InputError("grade", "\"" + query + "\"",
                   "unknown grade; known: " + known +
                       (cube ? " (no grade with cube strength " + formatNumber(*cube) + " MPa" +
                                   (fibres ? " and fibres" : "") + ")"
                             : ""));
}

}  // namespace sccmix::core

#include "CompressiveClasses_EN206.h"

#include <cctype>

#include "Errors.h"

namespace sccmix::core {

std::vector<CompressiveClass> en206CompressiveClasses() {
  return {{"C8/10", 8, 10},   {"C12/15", 12, 15}, {"C16/20", 16, 20},   {"C20/25", 20, 25},
          {"C25/30", 25, 30}, {"C30/37", 30, 37}, {"C35/45", 35, 45},   {"C40/50", 40, 50},
          {"C45/55", 45, 55}, {"C50/60", 50, 60}, {"C55/67", 55, 67},   {"C60/75", 60, 75},
          {"C70/85", 70, 85}, {"C80/95", 80, 95}, {"C90/105", 90, 105}, {"C100/115", 100, 115}};
}

void validateCompressiveClasses(const std::vector<CompressiveClass>& cs) {
  if (cs.empty()) throw InputError("compressive_strength_classes", "[]", "give at least one class");
  for (size_t i = 0; i < cs.size(); ++i) {
    const std::string f = "compressive_strength_classes[" + std::to_string(i) + "]";
    if (cs[i].name.empty()) throw InputError(f + ".name", "\"\"", "a class needs a name");
    if (!(cs[i].cylinder_mpa > 0 && cs[i].cube_mpa > cs[i].cylinder_mpa))
      throw InputError(f + ".cube_mpa", formatNumber(cs[i].cube_mpa),
                       "must exceed cylinder_mpa " + formatNumber(cs[i].cylinder_mpa) + " > 0");
    if (i > 0 &&
        !(cs[i].cube_mpa > cs[i - 1].cube_mpa && cs[i].cylinder_mpa > cs[i - 1].cylinder_mpa))
      throw InputError(f + ".cube_mpa", formatNumber(cs[i].cube_mpa),
                       "classes must be listed with increasing strengths");
  }
}

double cylinderPerCube(const std::vector<CompressiveClass>& cs, double cube) {
  if (cube <= cs.front().cube_mpa) return cs.front().cylinder_mpa / cs.front().cube_mpa;
  if (cube >= cs.back().cube_mpa) return cs.back().cylinder_mpa / cs.back().cube_mpa;
  size_t i = 1;
  while (cs[i].cube_mpa < cube) ++i;
  return (cs[i].cylinder_mpa - cs[i - 1].cylinder_mpa) / (cs[i].cube_mpa - cs[i - 1].cube_mpa);
}

double cylinderFromCubeMpa(const std::vector<CompressiveClass>& cs, double cube) {
  if (cube <= cs.front().cube_mpa || cube >= cs.back().cube_mpa)
    return cube * cylinderPerCube(cs, cube);
  size_t i = 1;
  while (cs[i].cube_mpa < cube) ++i;
  return cs[i - 1].cylinder_mpa + (cube - cs[i - 1].cube_mpa) * cylinderPerCube(cs, cube);
}

std::optional<std::string> compressiveClassMet(const std::vector<CompressiveClass>& cs, double cube,
                                               double cylinder) {
  std::optional<std::string> met;
  // Round-off of the conversion must not cost a class: 1e-9 MPa of slack.
  constexpr double kSlackMpa = 1e-9;
  for (const auto& c : cs)
    if (c.cube_mpa <= cube + kSlackMpa && c.cylinder_mpa <= cylinder + kSlackMpa) met = c.name;
  return met;
}

const CompressiveClass& findCompressiveClass(const std::vector<CompressiveClass>& cs,
                                             const std::string& name) {
  auto canonical = [](const std::string& s) {
    std::string out;
    for (char ch : s)
      if (!std::isspace(static_cast<unsigned char>(ch)))
        out += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return out;
  };
  const std::string q = canonical(name);
  for (const auto& c : cs)
    if (canonical(c.name) == q) return c;
  std::string known;
  for (const auto& c : cs) known += (known.empty() ? "" : ", ") + c.name;
  throw InputError("strength_class", "\"" + name + "\"",
                   "not an EN 206 compressive-strength class; known: " + known);
}

}  // namespace sccmix::core

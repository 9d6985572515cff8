#include "Classes_EN206.h"

#include <cmath>

#include "Errors.h"

namespace sccmix::core {

ClassRules en206Classes() {
  ClassRules r;
  r.rounding["SF"] = 10;
  auto add = [&](const char* name, const char* family, const char* quantity,
                 std::optional<double> min, std::optional<double> max, bool max_inclusive = true,
                 std::optional<int> bars = std::nullopt, const char* note = "") {
    ClassLimit c;
    c.name = name;
    c.family = family;
    c.quantity = quantity;
    c.min = min;
    c.max = max;
    c.max_inclusive = max_inclusive;
    c.bars = bars;
    c.note = note;
    r.classes.push_back(c);
  };
  const auto none = std::nullopt;
  add("SF1", "SF", "slump_flow_spread_mm", 550, 650);
  add("SF2", "SF", "slump_flow_spread_mm", 660, 750);
  add("SF3", "SF", "slump_flow_spread_mm", 760, 850);
  add("VS1", "VS", "t500_s", none, 2.0, false, none, "EFNARC 2005: <= 2 s");
  add("VS2", "VS", "t500_s", 2.0, none, true, none, "EFNARC 2005: > 2 s");
  add("VF1", "VF", "v_funnel_s", none, 9.0, false, none, "(check) EFNARC: <= 8 s");
  add("VF2", "VF", "v_funnel_s", 9.0, 25.0, true, none, "(check) EFNARC: 9-25 s");
  add("PL1", "PL", "lbox_passing_ratio", 0.80, none, true, 2, "(check) EFNARC: PA1");
  add("PL2", "PL", "lbox_passing_ratio", 0.80, none, true, 3, "(check) EFNARC: PA2");
  add("PJ1", "PJ", "jring_blocking_step_mm", none, 10.0, true, 12, "(check) EN only");
  add("PJ2", "PJ", "jring_blocking_step_mm", none, 10.0, true, 16, "(check) EN only");
  add("SR1", "SR", "sieve_segregation_pct", none, 20.0, true, none, "(check)");
  add("SR2", "SR", "sieve_segregation_pct", none, 15.0, true, none, "(check)");
  return r;
}

void validateClassRules(const ClassRules& rules) {
  for (size_t i = 0; i < rules.classes.size(); ++i) {
    const ClassLimit& c = rules.classes[i];
    const std::string f = "classes[" + std::to_string(i) + "]";
    if (c.name.empty() || c.family.empty())
      throw InputError(f + ".name", "\"" + c.name + "\"", "a class needs a name and a family");
    if (!c.min && !c.max) throw InputError(f + ".min", "missing", "give min, max or both");
    if (c.min && c.max && *c.min > *c.max)
      throw InputError(f + ".min", formatNumber(*c.min), "must be <= max " + formatNumber(*c.max));
  }
  for (const auto& [family, res] : rules.rounding)
    if (!(res > 0)) throw InputError("rounding." + family, formatNumber(res), "must be > 0");
}

std::optional<std::string> classify(const ClassRules& rules, const std::string& family,
                                    double value, std::optional<int> bars) {
  if (!std::isfinite(value)) return std::nullopt;
  if (auto it = rules.rounding.find(family); it != rules.rounding.end() && it->second > 0)
    value = std::round(value / it->second) * it->second;
  std::optional<std::string> found;
  for (const ClassLimit& c : rules.classes) {
    if (c.family != family) continue;
    if (c.bars && (!bars || *bars != *c.bars)) continue;
    if (c.min && (c.min_inclusive ? value < *c.min : value <= *c.min)) continue;
    if (c.max && (c.max_inclusive ? value > *c.max : value >= *c.max)) continue;
    found = c.name;  // the last one listed wins
  }
  return found;
}

std::map<std::string, std::string> FreshClasses::asMap() const {
  std::map<std::string, std::string> m;
  if (sf) m["SF"] = *sf;
  if (vs) m["VS"] = *vs;
  if (vf) m["VF"] = *vf;
  if (pl) m["PL"] = *pl;
  if (pj) m["PJ"] = *pj;
  if (sr) m["SR"] = *sr;
  return m;
}

FreshClasses classifyFresh(const ClassRules& rules, const FreshProperties& p) {
  FreshClasses c;
  if (p.slump_flow_spread_mm) c.sf = classify(rules, "SF", *p.slump_flow_spread_mm);
  if (p.t500_s) c.vs = classify(rules, "VS", *p.t500_s);
  if (p.v_funnel_s) c.vf = classify(rules, "VF", *p.v_funnel_s);
  if (p.lbox_passing_ratio) c.pl = classify(rules, "PL", *p.lbox_passing_ratio, p.lbox_bars);
  if (p.jring_blocking_step_mm)
    c.pj = classify(rules, "PJ", *p.jring_blocking_step_mm, p.jring_bars);
  if (p.sieve_segregation_pct) c.sr = classify(rules, "SR", *p.sieve_segregation_pct);
  return c;
}

std::string jringBlockingRating(double sf_minus_sfj_mm, double minimal_mm, double noticeable_mm) {
  if (sf_minus_sfj_mm < minimal_mm) return "no visible blocking";
  if (sf_minus_sfj_mm <= noticeable_mm) return "minimal to noticeable blocking";
  return "noticeable to extreme blocking";
}

}  // namespace sccmix::core

#include "GradeInterpolation.h"

#include <algorithm>
#include <cmath>

#include "Errors.h"

namespace sccmix::core {

namespace {

/// Bisection steps on w/b: (0.9 / 2^60) is far below any figure printed.
constexpr int kBisectionSteps = 60;

std::string grades(const std::vector<const Grade*>& gs) {
  std::string s;
  for (const Grade* g : gs) s += (s.empty() ? "" : ", ") + formatNumber(g->cube_strength_mpa);
  return s;
}

}  // namespace

bool sameFamily(const Grade& a, const Grade& b) {
  // The solid phases that are not binder: fillers and aggregates.
  auto skeleton = [](const Grade& g) {
    std::vector<std::string> v;
    for (const auto& s : g.solid_phases)
      if (std::find(g.binder.begin(), g.binder.end(), s) == g.binder.end()) v.push_back(s);
    std::sort(v.begin(), v.end());
    return v;
  };
  return skeleton(a) == skeleton(b);
}

GradeNeighbours neighbourGrades(const std::vector<Grade>& all, double f) {
  std::vector<const Grade*> plain, fibre;
  for (const auto& g : all) (g.fibres_volume_fraction > 0 ? fibre : plain).push_back(&g);
  auto bracket = [f](const std::vector<const Grade*>& gs, GradeNeighbours& n) {
    for (const Grade* g : gs) {
      if (g->cube_strength_mpa < f &&
          (!n.lower || g->cube_strength_mpa > n.lower->cube_strength_mpa))
        n.lower = g;
      if (g->cube_strength_mpa >= f &&
          (!n.upper || g->cube_strength_mpa < n.upper->cube_strength_mpa))
        n.upper = g;
    }
  };
  GradeNeighbours n;
  bracket(plain, n);
  if (!n.upper) bracket(fibre, n);  // above the strongest grade without fibres
  if (!n.upper || (!n.lower && f < n.upper->cube_strength_mpa)) {
    std::vector<const Grade*> gs = plain;
    gs.insert(gs.end(), fibre.begin(), fibre.end());
    throw InputError("target mean cube strength", formatNumber(f) + " MPa",
                     "outside the reference grades' cube strengths (" + grades(gs) + " MPa)");
  }
  if (!n.lower) n.lower = n.upper;
  const double span = n.upper->cube_strength_mpa - n.lower->cube_strength_mpa;
  n.weight = span > 0 ? (f - n.lower->cube_strength_mpa) / span : 1.0;
  return n;
}

double waterToBinderFor(const CalibratedStrengthModel& m, StrengthComposition c, double target,
                        double rho_w) {
  double binder = c.cement_kg_m3;
  for (const auto& a : c.additions) binder += a.mass_kg_m3;
  const std::vector<double> p = m.values();
  auto strengthAt = [&](double wb) {
    c.water_kg_m3 = wb * binder;
    c.water_volume_m3 = c.water_kg_m3 / rho_w;
    return m.model->cubeStrengthMpa(c, p);
  };
  double lo = kMinWaterToBinder, hi = kMaxWaterToBinder;  // strength falls with w/b
  if (strengthAt(lo) < target || strengthAt(hi) > target)
    throw InputError("target mean cube strength", formatNumber(target) + " MPa",
                     "not reached by any water/binder in [" + formatNumber(lo) + ", " +
                         formatNumber(hi) + "] with this binder (" + m.model->id() + ": " +
                         formatNumber(strengthAt(lo)) + "-" + formatNumber(strengthAt(hi)) +
                         " MPa)");
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    (strengthAt(mid) >= target ? lo : hi) = mid;
  }
  return lo;  // the largest w/b that still reaches the target
}

InterpolatedGrade interpolateGrade(const std::vector<Grade>& all, double fck,
                                   const StrengthModels& models,
                                   const ReferenceMixLoader& reference, const std::string& id) {
  InterpolatedGrade r;
  const CalibratedStrengthModel& model = models.get();
  r.characteristic_cube_strength_mpa = fck;
  r.margin_mpa = models.margin_mpa;
  r.target_mean_cube_strength_mpa = fck + models.margin_mpa;
  r.strength_model = model.model->id();
  const double f = r.target_mean_cube_strength_mpa;
  const double fmin = model.fit.min_cube_strength_mpa, fmax = model.fit.max_cube_strength_mpa;
  if (!(f >= fmin && f <= fmax))
    throw InputError("strength_mpa", formatNumber(fck) + " MPa",
                     "its target mean strength " + formatNumber(f) + " MPa (f_ck + " +
                         formatNumber(models.margin_mpa) +
                         " MPa) lies outside the strength model's calibration range " +
                         formatNumber(fmin) + "-" + formatNumber(fmax) + " MPa");
  r.neighbours = neighbourGrades(all, f);
  const Grade& lo = *r.neighbours.lower;
  const Grade& up = *r.neighbours.upper;
  // The nearer neighbour (the upper one at equal distance) gives the family.
  const double w0 = r.neighbours.weight;
  const Grade& base = w0 >= 0.5 ? up : lo;
  const Grade& other = w0 >= 0.5 ? lo : up;
  const double w = r.neighbours.weight;
  // Across families (other fillers or aggregates, e.g. 100 -> 140 MPa, where the
  // coarse aggregate goes) the nearer grade's figures hold.
  const bool family = sameFamily(lo, up);
  r.interpolated = family;
  const bool upper = &base == &up;
  auto mix = [w, family, upper](double a, double b) {
    return family ? (1 - w) * a + w * b : (upper ? b : a);
  };
  Grade& g = r.grade;
  g = base;
  g.id = id;
  g.aliases.clear();
  g.strength_class.reset();
  g.cube_strength_mpa = f;
  g.fibres_volume_fraction = 0;
  g.target_viscosity_with_fibres_pa_s.reset();
  g.superplasticiser_to_water = mix(lo.superplasticiser_to_water, up.superplasticiser_to_water);
  g.paste_to_solids = mix(lo.paste_to_solids, up.paste_to_solids);
  g.target_viscosity_pa_s = mix(lo.target_viscosity_pa_s, up.target_viscosity_pa_s);
  // The nearer grade's reference binder, with the water the model asks for.
  if (base.reference_mix.empty())
    throw InputError("grades[" + base.id + "].reference_mix", "missing",
                     "the w/b of an interpolated grade comes from this grade's reference mix");
  StrengthComposition binder = strengthCompositionOf(reference(base.reference_mix));
  binder.air_volume_m3 = 0;
  const double rho_w =
      binder.water_kg_m3 > 0 ? binder.water_kg_m3 / binder.water_volume_m3 : 1000.0;
  g.water_to_binder = waterToBinderFor(model, binder, f, rho_w);
  const std::string figures =
      family ? "interpolated"
             : "of grade " + base.id + " (grade " + other.id + " is of another family)";
  g.target_reason =
      family
          ? "interpolated between grades " + lo.id + " (" + formatNumber(lo.target_viscosity_pa_s) +
                " Pa s) and " + up.id + " (" + formatNumber(up.target_viscosity_pa_s) + " Pa s)"
          : "grade " + base.id + "'s target (grade " + other.id + " is of another family)";
  r.rule = "f_cm = f_ck,cube + " + formatNumber(models.margin_mpa) + " = " + formatNumber(f) +
           " MPa between grades " + lo.id + " (" + formatNumber(lo.cube_strength_mpa) +
           " MPa) and " + up.id + " (" + formatNumber(up.cube_strength_mpa) + " MPa), weight " +
           formatNumber(w) + ": binder, solid phases and bounds of grade " + base.id +
           "; SP/w, paste/solids and target viscosity " + figures + "; w/b " +
           formatNumber(g.water_to_binder) + " from " + model.model->id() + " for the binder of " +
           base.reference_mix;
  return r;
}

}  // namespace sccmix::core

#pragma once
// Designs for any strength: a grade made for a characteristic cube strength
// f_ck,cube between the reference grades (data/grades.json), for the design
// search (DesignSearch.h) with its strength constraint (docs/strength.md).
//
//   target mean strength   f_cm = f_ck,cube + margin (data/strength_model.json);
//   neighbours             the grades whose cube strengths bracket f_cm: lower =
//                          the strongest grade below f_cm, upper = the weakest at or
//                          above it; grades without fibres first (a grade with fibres
//                          only where none without brackets f_cm, e.g. above 140 MPa);
//   weight                 w = (f_cm - f_lower) / (f_upper - f_lower);
//   binder type, solid     the nearer neighbour's (w >= 0.5: the upper one), with
//   phases, bounds         its reference mix;
//   SP/water, paste/solids (1 - w) lower + w upper, where both neighbours are of one
//   target viscosity       family (sameFamily: the same fillers and aggregates, the
//                          solid phases beyond the binder); across families (100 -> 140 MPa, where
//                          the coarse aggregate goes) the nearer grade's; the request's target
//                          viscosity, if it gives one, wins;
//   water/binder           from the strength model: the w/b at which the default
//                          model predicts f_cm for the nearer grade's reference
//                          mix's binder (its cement and cement replacements, kg/m3);
//   fibres                 none (the strength models do not count fibres).
// The reference grades' cube strengths are their lab mixes' measured (mean)
// strengths, hence the interpolation at f_cm rather than at f_ck.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "Grades.h"
#include "Recipe.h"
#include "Strength.h"

namespace sccmix::core {

struct GradeNeighbours {
  const Grade* lower = nullptr;  ///< equal to upper at the ends of the range
  const Grade* upper = nullptr;
  double weight = 1;  ///< of the upper grade
};

/// The same solid phases beyond the binder (fillers and aggregates).
bool sameFamily(const Grade& a, const Grade& b);

/// The neighbours of the target mean cube strength f_cm (MPa). Throws
/// InputError when f_cm lies outside the grades' strengths.
GradeNeighbours neighbourGrades(const std::vector<Grade>& grades, double target_mean_mpa);

struct InterpolatedGrade {
  Grade grade;
  GradeNeighbours neighbours;
  double characteristic_cube_strength_mpa = 0;
  double target_mean_cube_strength_mpa = 0;
  double margin_mpa = 0;
  std::string strength_model;  ///< id of the model the w/b comes from
  bool interpolated = true;    ///< false: across families, the nearer grade's figures
  std::string rule;            ///< the rule, in words, with the figures
};

/// Largest and smallest water/binder the w/b search tries.
constexpr double kMinWaterToBinder = 0.10;
constexpr double kMaxWaterToBinder = 1.00;

/// Reads a reference mix by id (the app's reader).
using ReferenceMixLoader = std::function<Recipe(const std::string& mix_id)>;

/// The grade for f_ck,cube (MPa), named `id`; the nearer neighbour's reference
/// mix (read with `reference`) gives the binder proportions that fix the w/b.
/// Throws InputError (field "strength_mpa") when f_cm lies outside the strength
/// model's calibration range, or when no w/b in [kMinWaterToBinder,
/// kMaxWaterToBinder] reaches it.
InterpolatedGrade interpolateGrade(const std::vector<Grade>& grades, double characteristic_cube_mpa,
                                   const StrengthModels& models,
                                   const ReferenceMixLoader& reference, const std::string& id);

/// The water/binder at which `model` predicts `target_mpa` for `binder` (its
/// cement and additions; water and air are set here), by bisection.
double waterToBinderFor(const CalibratedStrengthModel& model, StrengthComposition binder,
                        double target_mpa, double water_density_kg_m3);

}  // namespace sccmix::core

#pragma once
// Recipes of the thesis built in code (densities as in data/materials.json), so
// that core tests need no files.
#include <string>
#include <utility>
#include <vector>

#include "core/Recipe.h"

namespace testmix {

inline sccmix::core::MaterialLibrary thesisLibrary() {
  using sccmix::core::MaterialKind;
  sccmix::core::MaterialLibrary lib;
  lib.add({"cement", MaterialKind::Binder, "", 0, 2950, 0.12, 0.83, false});
  lib.add({"micro_silica", MaterialKind::Crm, "micro_silica", 1, 2200, 0.6, 0.014, false});
  lib.add({"fly_ash", MaterialKind::Crm, "fly_ash", 2, 2300, 0.04, 0.008, false});
  lib.add({"ggbs", MaterialKind::Crm, "ggbs", 3, 2900, 0.07, 0.07, false});
  lib.add(
      {"limestone_powder", MaterialKind::Filler, "limestone_powder", 4, 2400, 0.04, 0.03, false});
  lib.add({"quartz_sand", MaterialKind::FineAggregate, "quartz_sand", 5, 2650, 0.08, 0.01, true});
  lib.add({"sand", MaterialKind::FineAggregate, "sand", 6, 2650, 0.015, 0.005, true});
  lib.add({"coarse_aggregate", MaterialKind::CoarseAggregate, "coarse_aggregate", 7, 2800, 0.015,
           0.008, true});
  lib.add({"water", MaterialKind::Water, "", 0, 1000, 0.002, 0.0003, false});
  lib.add({"superplasticiser", MaterialKind::Admixture, "", 0, 1070, 2.5, 1.9, false});
  lib.add({"vma", MaterialKind::Admixture, "", 0, 1100, 5, 1.5, false});
  return lib;
}

inline sccmix::core::Recipe makeRecipe(const std::vector<std::pair<std::string, double>>& kg,
                                       const sccmix::core::MaterialLibrary& lib = thesisLibrary()) {
  sccmix::core::Recipe r;
  for (const auto& [name, mass] : kg) {
    const sccmix::core::Material& m = lib.get(name, "kg_per_m3." + name);
    r.constituents.push_back({name, m.name, m.kind, m.phase, m.phase_order, mass, m.density_kg_m3});
  }
  return r;
}

/// Mix 4 (= Mix 6 without fibres), SP = 0.14 x water.
inline sccmix::core::Recipe mix4() {
  sccmix::core::Recipe r = makeRecipe({{"cement", 500},
                                       {"micro_silica", 75},
                                       {"limestone_powder", 200},
                                       {"sand", 700},
                                       {"coarse_aggregate", 833},
                                       {"water", 138},
                                       {"superplasticiser", 0.14 * 138}});
  r.id = "mix4";
  r.paste_viscosity_pa_s = 0.40;
  return r;
}

inline sccmix::core::Recipe mix6() {
  sccmix::core::Recipe r = mix4();
  r.id = "mix6";
  r.fibres = sccmix::core::Fibres{0.005, 0.030, 0.00055, 7800};
  return r;
}

/// Mix 8: UHPC with two quartz-sand fractions and 2.5 % fibres.
inline sccmix::core::Recipe mix8() {
  sccmix::core::Recipe r = makeRecipe({{"cement", 543.5},
                                       {"micro_silica", 214},
                                       {"ggbs", 311.5},
                                       {"quartz_sand_9_300um", 470},
                                       {"quartz_sand_250_600um", 470},
                                       {"water", 188},
                                       {"superplasticiser", 0.28 * 188}});
  r.id = "mix8";
  r.fibres = sccmix::core::Fibres{0.025, 0.030, 0.00055, 7800};
  return r;
}

}  // namespace testmix

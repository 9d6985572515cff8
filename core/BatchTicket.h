#pragma once
// A batch ticket: the amounts of every constituent of a recipe for a batch
// of a given volume (0.014 m3 for an L-box trial, 6 m3 for a truck).
//
// A recipe gives kg per nominal m3, but its volumes need not add up to
// exactly 1 m3 (the thesis's own mixes lie within 0.981-1.010 m3). By default
// the ticket is yield-corrected: every amount is scaled by
// batch_volume / recipe_volume, so the batch really fills the batch volume.
// With `yield_correction = false` the amounts are kg/m3 x batch volume and
// the ticket reports the volume they actually make.
#include <string>
#include <vector>

#include "Recipe.h"

namespace sccmix::core {

struct BatchOptions {
  double batch_volume_m3 = 1.0;  ///< [min_batch_volume_m3, max_batch_volume_m3]
  bool yield_correction = true;
  /// A 1 l trial batch at the least: below it the SP of a typical mix (5-20 kg/m3) is under
  /// 5-20 g and the ticket's figures stop being weighable.
  double min_batch_volume_m3 = 0.001;
  double max_batch_volume_m3 = 100.0;  ///< a sanity limit (a large truck holds 12 m3)
};

struct BatchLine {
  std::string ingredient;  ///< constituent name as in the recipe, "steel_fibre" for fibres
  std::string unit;        ///< "kg"
  double amount = 0;
  double kg_per_m3 = 0;  ///< the recipe's figure
};

struct BatchTicket {
  std::string recipe_id;
  double batch_volume_m3 = 0;
  double recipe_volume_m3 = 0;  ///< what 1 nominal m3 of the recipe really makes (with air)
  double scale = 0;             ///< amount = kg_per_m3 x scale
  double yield_m3 = 0;          ///< volume the batch makes: recipe_volume_m3 x scale
  bool yield_corrected = true;
  std::vector<BatchLine> lines;  ///< in batching order: binder, CRMs, fillers, fine and coarse
                                 ///< aggregate, water, admixtures, then fibres
  double total_mass_kg = 0;
};

/// Scales a recipe to a batch. Throws InputError for a batch volume outside
/// (0, max] or a recipe of zero volume.
BatchTicket makeBatchTicket(const Recipe& recipe, const BatchOptions& options);

}  // namespace sccmix::core

#include "BatchTicket.h"

#include <algorithm>
#include <cmath>

#include "Errors.h"

namespace sccmix::core {

namespace {
int kindRank(MaterialKind k) {
  switch (k) {
    case MaterialKind::Binder:
      return 0;
    case MaterialKind::Crm:
      return 1;
    case MaterialKind::Filler:
      return 2;
    case MaterialKind::FineAggregate:
      return 3;
    case MaterialKind::CoarseAggregate:
      return 4;
    case MaterialKind::Water:
      return 5;
    case MaterialKind::Admixture:
      return 6;
    case MaterialKind::Fibre:
      return 7;
  }
  return 8;
}
}  // namespace

BatchTicket makeBatchTicket(const Recipe& recipe, const BatchOptions& o) {
  if (!std::isfinite(o.batch_volume_m3) || !(o.batch_volume_m3 >= o.min_batch_volume_m3))
    throw InputError(
        "batch_volume_m3", formatNumber(o.batch_volume_m3),
        "must be >= " + formatNumber(o.min_batch_volume_m3) + " m3 (a 1 l trial batch)");
  if (o.batch_volume_m3 > o.max_batch_volume_m3)
    throw InputError("batch_volume_m3", formatNumber(o.batch_volume_m3),
                     "must be <= " + formatNumber(o.max_batch_volume_m3) + " m3");
  BatchTicket t;
  t.recipe_id = recipe.id;
  t.batch_volume_m3 = o.batch_volume_m3;
  double volume = 0;
  for (const auto& c : recipe.constituents) volume += c.volumeM3();
  if (recipe.fibres) volume += recipe.fibres->volume_fraction;
  volume += recipe.air_content;
  if (!(volume > 0))
    throw InputError("recipe " + recipe.id + " volume_m3", formatNumber(volume), "must be > 0");
  t.recipe_volume_m3 = volume;
  t.yield_corrected = o.yield_correction;
  t.scale = o.yield_correction ? o.batch_volume_m3 / volume : o.batch_volume_m3;
  t.yield_m3 = volume * t.scale;
  // Batching order: binder, CRMs, fillers, aggregates fine to coarse, water,
  // admixtures (stable: recipe order within a kind).
  std::vector<const Constituent*> order;
  for (const auto& c : recipe.constituents) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(), [](const Constituent* a, const Constituent* b) {
    return kindRank(a->kind) < kindRank(b->kind);
  });
  for (const Constituent* c : order) {
    t.lines.push_back({c->name, "kg", c->mass_kg_m3 * t.scale, c->mass_kg_m3});
    t.total_mass_kg += c->mass_kg_m3 * t.scale;
  }
  if (recipe.fibres && recipe.fibres->volume_fraction > 0) {
    const double kg = recipe.fibres->massKgPerM3();
    t.lines.push_back({"steel_fibre", "kg", kg * t.scale, kg});
    t.total_mass_kg += kg * t.scale;
  }
  return t;
}

}  // namespace sccmix::core

#pragma once
// The material library: what each constituent of a recipe is (its role in the
// mix model's volumes), its density, and the economic and CO2 figures that the
// design search may minimise. Data lives in data/materials.json; this is the
// plain in-memory form, filled by the app's reader.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sccmix::core {

/// Role of a constituent in the mix model: which volume (paste, solids) and
/// which viscosity step ([4.1]-[4.2]) it counts in.
enum class MaterialKind {
  Binder,           ///< cement: part of the paste and of the binder
  Crm,              ///< cement replacement (GGBS, micro-silica, fly ash): binder, solid phase
  Filler,           ///< limestone powder: solid phase, not binder
  FineAggregate,    ///< sand, quartz sand (< 2 mm here)
  CoarseAggregate,  ///< coarse aggregate (4-10 mm here)
  Water,
  Admixture,  ///< superplasticiser, VMA: liquids, part of the paste
  Fibre,
};

const char* toString(MaterialKind kind);
std::optional<MaterialKind> materialKindFromString(const std::string& s);

/// True for constituents that form solid phases in the viscosity model [4.1].
bool isSolidPhaseKind(MaterialKind kind);

struct Material {
  std::string name;
  MaterialKind kind = MaterialKind::Filler;
  std::string phase;    ///< solid phase it belongs to (empty for liquids/cement)
  int phase_order = 0;  ///< default position of the phase, finest first
  double density_kg_m3 = 0;
  double price_eur_per_kg = 0;
  double co2_kg_per_kg = 0;
  bool fractions = false;  ///< NAME_SUFFIX entries are size fractions of this material
};

class MaterialLibrary {
 public:
  void add(Material material);
  /// Finds a material by name; a size fraction "sand_0_2mm" resolves to
  /// "sand" when sand allows fractions. nullptr when unknown.
  const Material* find(const std::string& name) const;
  /// Like find, but throws InputError naming the field when unknown.
  const Material& get(const std::string& name, const std::string& field) const;
  std::vector<std::string> names() const;
  bool empty() const { return materials_.empty(); }

 private:
  std::map<std::string, Material> materials_;
};

}  // namespace sccmix::core

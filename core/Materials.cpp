#include "Materials.h"

#include "Errors.h"

namespace sccmix::core {

namespace {
struct KindName {
  MaterialKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {
    {MaterialKind::Binder, "binder"},
    {MaterialKind::Crm, "crm"},
    {MaterialKind::Filler, "filler"},
    {MaterialKind::FineAggregate, "fine_aggregate"},
    {MaterialKind::CoarseAggregate, "coarse_aggregate"},
    {MaterialKind::Water, "water"},
    {MaterialKind::Admixture, "admixture"},
    {MaterialKind::Fibre, "fibre"},
};
}  // namespace

const char* toString(MaterialKind kind) {
  for (const auto& k : kKindNames)
    if (k.kind == kind) return k.name;
  return "unknown";
}

std::optional<MaterialKind> materialKindFromString(const std::string& s) {
  for (const auto& k : kKindNames)
    if (s == k.name) return k.kind;
  return std::nullopt;
}

bool isSolidPhaseKind(MaterialKind kind) {
  return kind == MaterialKind::Crm || kind == MaterialKind::Filler ||
         kind == MaterialKind::FineAggregate || kind == MaterialKind::CoarseAggregate;
}

void MaterialLibrary::add(Material m) {
  std::string key = m.name;
  materials_[key] = std::move(m);
}

const Material* MaterialLibrary::find(const std::string& name) const {
  if (auto it = materials_.find(name); it != materials_.end()) return &it->second;
  // Size fractions: the longest material name that prefixes NAME_ and allows fractions.
  const Material* best = nullptr;
  for (const auto& [key, m] : materials_) {
    if (!m.fractions || name.size() <= key.size() + 1) continue;
    if (name.compare(0, key.size(), key) == 0 && name[key.size()] == '_' &&
        (!best || key.size() > best->name.size()))
      best = &m;
  }
  return best;
}

const Material& MaterialLibrary::get(const std::string& name, const std::string& field) const {
  if (const Material* m = find(name)) return *m;
  std::string known;
  for (const auto& [key, m] : materials_) known += (known.empty() ? "" : ", ") + key;
  throw InputError(field, "\"" + name + "\"",
                   "unknown constituent; known: " + known + " (size fractions as NAME_SUFFIX)");
}

std::vector<std::string> MaterialLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& [key, m] : materials_) out.push_back(key);
  return out;
}

}  // namespace sccmix::core

// libFuzzer target for the recipe reader: bytes -> parseJsonText ->
// parseRecipe against the shipped material library, then what a read recipe
// feeds: its JSON (recipeToJson, dump, read back), its summary (volumes and
// ratios) and the viscosity model. A core::Error is the reader's answer to
// bad input; anything else (another exception, a broken round trip, a
// sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/AppContext.h"
#include "app/JsonFile.h"
#include "app/RecipeFile.h"
#include "core/Errors.h"
#include "core/Recipe.h"
#include "core/Viscosity.h"

namespace sccmix::fuzz {
namespace {

/// The material library and the paste model of data/, read once.
const app::AppContext& context() {
  static const app::AppContext ctx = [] {
    app::GlobalOptions options;
    options.data_dir = SCCMIX_FUZZ_DATA_DIR;
    app::AppContext c(options);
    c.materials();
    c.pasteModel();
    return c;
  }();
  return ctx;
}

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_recipe finding: %s\n", what.c_str());
  std::abort();
}

/// A recipe sccmix writes must read back to the same constituents.
void checkRoundTrip(const core::Recipe& recipe, const std::string& dumped) {
  app::LoadedRecipe again;
  try {
    again = app::parseRecipe(app::parseJsonText(dumped, "fuzz round trip"), context().materials(),
                             "fuzz");
  } catch (const core::Error& e) {
    finding(std::string("recipeToJson output does not read back: ") + e.what() + "\n" + dumped);
  }
  const auto& a = recipe.constituents;
  const auto& b = again.recipe.constituents;
  if (a.size() != b.size()) finding("round trip changes the constituent count\n" + dumped);
  for (const auto& c : a) {
    const int i = again.recipe.indexOf(c.name);
    if (i < 0) finding("round trip loses constituent " + c.name + "\n" + dumped);
    if (b[static_cast<size_t>(i)].mass_kg_m3 != c.mass_kg_m3 ||
        b[static_cast<size_t>(i)].density_kg_m3 != c.density_kg_m3)
      finding("round trip changes constituent " + c.name + "\n" + dumped);
  }
}

}  // namespace
}  // namespace sccmix::fuzz

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  sccmix::fuzz::context();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sccmix;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const app::AppContext& ctx = fuzz::context();
  app::LoadedRecipe loaded;
  try {
    loaded = app::parseRecipe(app::parseJsonText(text, "fuzz"), ctx.materials(), "fuzz");
  } catch (const core::Error&) {
    return 0;  // bad input, reported as such
  }
  const std::string dumped = app::recipeToJson(loaded.recipe).dump();
  fuzz::checkRoundTrip(loaded.recipe, dumped);
  try {
    (void)core::computeRecipeSummary(loaded.recipe);
  } catch (const core::Error&) {
    // a volume balance beyond the error tolerance
  }
  try {
    core::ViscosityOptions options;
    options.paste_model = ctx.pasteModel();
    (void)core::estimateViscosity(loaded.recipe, options);
  } catch (const core::Error&) {
    // a recipe the model cannot take (no paste viscosity, a phase fraction >= 1, ...)
  }
  return 0;
}

// Inputs the fuzz targets of tests/fuzz found (docs/fuzzing.md), minimised,
// fed through the same path as the target: parseJsonText, then the recipe or
// correlation-table reader. Each must end in a core::Error (the reader's
// answer to bad input) or in success; before the fixes they escaped as
// nlohmann exceptions, which the executable reports as an internal fault.
#include <gtest/gtest.h>

#include <string>

#include "AppContext.h"
#include "DataFiles.h"
#include "JsonFile.h"
#include "RecipeFile.h"
#include "core/Errors.h"

namespace {

using sccmix::core::Error;

const sccmix::core::MaterialLibrary& materials() {
  static const sccmix::app::AppContext ctx(sccmix::app::GlobalOptions{SCCMIX_DATA_DIR, "", true});
  return ctx.materials();
}

/// fuzz_recipe's path.
void readRecipe(const std::string& text) {
  sccmix::app::parseRecipe(sccmix::app::parseJsonText(text, "fuzz"), materials(), "fuzz");
}

/// fuzz_table's path.
void readTable(const std::string& text) {
  sccmix::app::correlationTableFromJson(sccmix::app::parseJsonText(text, "fuzz"), "fuzz");
}

// A number beyond double's range: nlohmann throws json::out_of_range 406
// ("number overflow") from the parser.
TEST(FuzzRegressions, RecipeNumberOverflowIsAnError) {
  EXPECT_THROW(readRecipe(R"({"kg_per_m3": {"cement": 1e400}})"), Error);
  EXPECT_THROW(readRecipe(R"({"kg_per_m3": {"cement": -1e400}})"), Error);
  EXPECT_THROW(readRecipe("1e400"), Error);
}

TEST(FuzzRegressions, TableNumberOverflowIsAnError) {
  EXPECT_THROW(readTable(R"({"density_kg_m3": 1e400, "plastic_viscosity_pa_s": [6, 8]})"), Error);
  EXPECT_THROW(readTable(R"({"plastic_viscosity_pa_s": [6, 1.8e308]})"), Error);
}

// "id" or "name" that is not a string: json::value<std::string> throws
// json::type_error 302 ("type must be string, but is number").
TEST(FuzzRegressions, RecipeIdThatIsNotAStringIsAnError) {
  EXPECT_THROW(readRecipe(R"({"id": 0})"), Error);
  EXPECT_THROW(readRecipe(R"({"id": [], "kg_per_m3": {"water": 1}})"), Error);
}

TEST(FuzzRegressions, RecipeNameThatIsNotAStringIsAnError) {
  EXPECT_THROW(readRecipe(R"({"name": 0})"), Error);
  EXPECT_THROW(readRecipe(R"({"name": null, "kg_per_m3": {"water": 1}})"), Error);
}

}  // namespace

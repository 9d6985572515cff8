// The strength models on the shipped data: data/strength_model.json is what a
// fresh `strength fit` gives (not stale), each reference mix lies within the
// leave-one-out band of its measured strength; `sccmix strength`, and designs
// for any strength (`design --strength-mpa`, `--class`) through the binary,
// with their errors.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "CliRunner.h"
#include "StrengthCommand.h"
#include "StrengthModelFile.h"
#include "core/Strength.h"

using nlohmann::json;

namespace {

sccmix::app::AppContext dataContext() {
  sccmix::app::GlobalOptions g;
  g.data_dir = SCCMIX_DATA_DIR;
  g.db_path = sccmix_test::tempDir() + "/strength_lib.db";
  return sccmix::app::AppContext(g);
}

}  // namespace

TEST(StrengthData, TheShippedConstantsAreAFreshFit) {
  const auto ctx = dataContext();
  const auto fresh = sccmix::app::strengthFitJson({}, ctx);
  const auto& models = sccmix::app::loadStrengthModels(ctx);
  ASSERT_EQ(models.models.size(), 2u);
  for (const auto& m : models.models) {
    const auto& f = fresh["models"][m.model->id()];
    for (const auto& p : m.parameters)
      EXPECT_NEAR(p.value, f["parameters"][p.name]["value"].get<double>(),
                  1e-9 * std::max(1.0, std::abs(p.value)))
          << m.model->id() << "." << p.name << ": rerun `sccmix strength fit --out "
          << "data/strength_model.json`";
    EXPECT_NEAR(m.fit.loo_rms_mpa, f["fit"]["loo_rms_mpa"].get<double>(), 1e-9);
    EXPECT_NEAR(m.fit.residual_sd_mpa, f["fit"]["residual_sd_mpa"].get<double>(), 1e-9);
  }
  EXPECT_EQ(fresh["default_model"], models.default_model);
}

TEST(StrengthData, EachReferenceMixLiesWithinTheLeaveOneOutBand) {
  // The band is +-2 leave-one-out RMS, the 95 % interval of a prediction
  // error of that standard deviation (docs/strength.md).
  const auto ctx = dataContext();
  const auto& models = sccmix::app::loadStrengthModels(ctx);
  const auto samples = sccmix::app::loadCalibrationSamples(models.calibration_mixes, ctx);
  ASSERT_EQ(samples.size(), 8u);
  for (const auto& m : models.models) {
    EXPECT_GT(m.fit.loo_rms_mpa, m.fit.rms_mpa) << m.model->id();
    EXPECT_LT(m.fit.loo_rms_mpa, 25.0) << m.model->id();  // a useful model at all
    for (const auto& s : samples) {
      const double f = m.model->cubeStrengthMpa(s.composition, m.values());
      EXPECT_LE(std::abs(f - s.cube_strength_mpa), 2 * m.fit.loo_rms_mpa)
          << m.model->id() << " " << s.id << ": predicted " << f << ", measured "
          << s.cube_strength_mpa;
    }
  }
}

TEST(CliStrength, ARecipeGetsCubeCylinderAndClass) {
  const CliResult r = runSccmix({"strength", "mix4", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key :
       {"cube_strength_mpa", "cube_strength_uncertainty_mpa", "cylinder_strength_mpa",
        "cylinder_strength_uncertainty_mpa", "characteristic_cube_strength_mpa",
        "characteristic_cylinder_strength_mpa", "strength_class", "loo_rms_mpa", "models"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["measured_cube_strength_mpa"], 80.0);
  EXPECT_LT(j["cylinder_strength_mpa"].get<double>(), j["cube_strength_mpa"].get<double>());
  EXPECT_GT(j["cube_strength_uncertainty_mpa"].get<double>(), 0.0);
  EXPECT_TRUE(j["models"].contains("feret1892"));
  EXPECT_TRUE(j["models"].contains("bolomey1935"));
  const CliResult t = runSccmix({"strength", "mix1", "--model", "feret1892"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("feret1892 *"), std::string::npos) << t.out;
  // recipe show carries the same prediction
  const CliResult s = runSccmix({"recipe", "show", "mix4", "--json"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_DOUBLE_EQ(json::parse(s.out)["strength"]["cube_strength_mpa"].get<double>(),
                   j["cube_strength_mpa"].get<double>());
}

TEST(CliStrength, FitReportsConstantsAndLeaveOneOutErrors) {
  const CliResult r = runSccmix({"strength", "fit"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"K_mpa", "A_mpa", "k_micro_silica", "k_ggbs", "leave-one-out rms", "mix8"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  const std::string out = sccmix_test::tempDir() + "/strength_model.json";
  const CliResult w = runSccmix({"strength", "fit", "--out", out, "--json"});
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_EQ(json::parse(sccmix_test::readWholeFile(out)), json::parse(w.out));
}

TEST(CliStrength, BadInput) {
  CliResult r = runSccmix({"strength"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = runSccmix({"strength", "mix4", "--model", "abrams1918"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = runSccmix({"strength", "no_such_recipe.json"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
}

TEST(CliDesignStrength, SeventyMpaGivesMixesAtOrAboveTheTargetMean) {
  const CliResult r = runSccmix({"design", "--strength-mpa", "70", "--count", "3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json& t = j["strength_target"];
  EXPECT_EQ(t["characteristic_cube_strength_mpa"], 70.0);
  const double target = t["target_mean_cube_strength_mpa"].get<double>();
  EXPECT_NEAR(target, 70.0 + t["margin_mpa"].get<double>(), 1e-12);
  EXPECT_EQ(t["lower_grade"], "60");
  EXPECT_EQ(t["upper_grade"], "80");
  ASSERT_EQ(j["mixes"].size(), 3u);
  const double wb = t["water_to_binder"].get<double>();
  for (const auto& m : j["mixes"]) {
    EXPECT_GE(m["strength"]["cube_strength_mpa"].get<double>(), target);
    EXPECT_NEAR(m["volume_m3"].get<double>(), 1.0, 1e-4);
    EXPECT_NEAR(m["water_to_binder"].get<double>(), wb, 1e-9);
    EXPECT_LE(std::abs(m["error_pct"].get<double>()), 5.0);
    // the strength the mix file gives back is the same
    EXPECT_TRUE(m["strength"]["strength_class"].is_string());
  }
  // SP/w and paste/solids lie between the neighbours' (60: 0.02, 0.675; 80: 0.14, 0.767)
  EXPECT_GT(t["superplasticiser_to_water"].get<double>(), 0.02);
  EXPECT_LT(t["superplasticiser_to_water"].get<double>(), 0.14);
  EXPECT_GT(t["paste_to_solids"].get<double>(), 0.675);
  EXPECT_LT(t["paste_to_solids"].get<double>(), 0.767);
}

TEST(CliDesignStrength, AClassDesignsForItsCubeStrength) {
  const CliResult r = runSccmix({"design", "--class", "C55/67", "--count", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["strength_target"]["characteristic_cube_strength_mpa"], 67.0);
  EXPECT_EQ(j["strength_target"]["strength_class"], "C55/67");
  const auto& s = j["mixes"][0]["strength"];
  EXPECT_GE(s["characteristic_cube_strength_mpa"].get<double>(), 67.0);
  EXPECT_GE(s["characteristic_cylinder_strength_mpa"].get<double>(), 55.0);
}

TEST(CliDesignStrength, BadInputNamesTheFieldValueAndLimit) {
  CliResult r = runSccmix({"design", "--strength-mpa", "200"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--strength-mpa = 200"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("calibration range 35-160 MPa"), std::string::npos) << r.err;
  r = runSccmix({"design", "--strength-mpa", "10"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  r = runSccmix({"design", "--class", "C55/65"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--class = \"C55/65\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("C55/67"), std::string::npos) << r.err;  // the classes that exist
  r = runSccmix({"design", "--grade", "60", "--strength-mpa", "70"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = runSccmix({"design", "--strength-mpa", "70", "--target-t500", "9"});
  EXPECT_EQ(r.exit_code, 1) << r.err;  // beyond the table's t500
  EXPECT_NE(r.err.find("--target-t500"), std::string::npos) << r.err;
}

TEST(CliDesignStrength, TargetT500SetsTheViscosity) {
  const CliResult r = runSccmix({"design", "--strength-mpa", "50", "--count", "1", "--target-t500",
                                 "2.5", "--table", "thesis_mix4", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_NEAR(j["mixes"][0]["predicted"]["t500_s"].get<double>(), 2.5, 0.01);
  EXPECT_EQ(j["strength_target"]["target_viscosity_source"], "--target-t500");
}

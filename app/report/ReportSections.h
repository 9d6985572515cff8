#pragma once
// The sections of an HTML report (ReportCommand.h): what is computed for a
// recipe or a designed mix (core's models: volumes, the stepwise viscosity,
// strength, classes, flow times from the design's flow-time source with its sd
// and the paste model's uncertainty), and the charts and tables drawn of it; a design's
// header; a simulation run's histories, profiles and particle views.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "AppContext.h"
#include "Database.h"
#include "FlowSource.h"
#include "core/Classes_EN206.h"
#include "core/Correlation.h"
#include "core/Recipe.h"
#include "core/Strength.h"
#include "core/Viscosity.h"
#include "report/Html.h"

namespace sccmix::app::report {

/// What every section reads: the models and tables of the context.
struct ReportContext {
  const AppContext* app = nullptr;
  /// Where the flow times come from: the design's source (FlowSource.h, --table / --model).
  const FlowSource* flow = nullptr;
  const core::StrengthModels* strength = nullptr;  ///< none: no strength section
  core::ClassRules rules;
  /// Relative (1 sigma) error of the paste model, for the flow-time band; 0: none.
  double paste_model_rms = 0;
  std::string version;  ///< "sccmix 0.1.0"
};

/// The flow times at the mix's viscosity and at eta (1 -+ sigma).
struct FlowBand {
  double sigma = 0;  ///< relative
  core::FlowTimePrediction low, high;
};

/// One recipe's computed figures.
struct MixFigures {
  std::string label;  ///< "mix 1", "Mix 4 (SCHSC, 80 MPa)"
  core::Recipe recipe;
  core::RecipeSummary summary;
  core::ViscosityResult viscosity;
  std::vector<core::StrengthPrediction> strengths;  ///< the default model first
  core::FlowTimePrediction predicted;               ///< at the viscosity with fibres
  std::optional<FlowBand> band;                     ///< where the paste viscosity is estimated
  core::FreshClasses classes;
};

/// Computes a recipe's figures. `paste_estimated`: its paste viscosity comes
/// from the paste model (a designed mix carries the model's value).
MixFigures mixFigures(const core::Recipe& recipe, const std::string& label, bool paste_estimated,
                      const ReportContext& rc);

/// Composition, viscosity steps, strength, classes and flow times of the
/// mixes (one or several, e.g. a design's), with charts; `id` prefixes the
/// chart ids; `target_mean_mpa` draws a design's target mean strength.
void mixesSection(HtmlDocument& doc, const std::vector<MixFigures>& mixes, const std::string& id,
                  const ReportContext& rc, std::optional<double> target_mean_mpa = std::nullopt);

/// The command line a design's stored inputs stand for ("sccmix design --grade 60 ...").
std::string designCommandLine(const nlohmann::json& inputs);

/// A design's header: grade or strength target, objective, viscosity target,
/// feasibility, and its provenance.
void designHeader(HtmlDocument& doc, const nlohmann::json& design, const std::string& ref,
                  const std::string& created_utc);

/// A simulation run: its figures, histories (spread or front against time,
/// the L-box depths), height profiles, views of the stored particles and
/// fibre orientation distributions where the run has them.
void runSection(HtmlDocument& doc, const SimulationRunRecord& run, const std::string& id,
                const ReportContext& rc);

}  // namespace sccmix::app::report

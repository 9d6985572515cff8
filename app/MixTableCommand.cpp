#include "MixTableCommand.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "AppContext.h"
#include "DataFiles.h"
#include "Database.h"
#include "DesignCommand.h"
#include "MixOutput.h"
#include "OptionChecks.h"
#include "TextTable.h"
#include "Warnings.h"
#include "core/Errors.h"

namespace sccmix::app {

using nlohmann::ordered_json;

namespace {

std::string csvNumber(const std::optional<double>& v, int digits) {
  return v ? fixed(*v, digits) : std::string();
}

/// The line under the tables: the source, its ranges, the marks.
std::string flowFootnote(const FlowSource& flow) {
  const core::FlowTimeSurrogate& s = *flow.surrogate;
  const core::FlowInputRanges& r = s.ranges();
  if (flow.model == "monotone")
    return "Predicted flow times from correlation table " + s.source() +
           " (* = extrapolated beyond its " + fixed(r.min[0], 0) + "-" + fixed(r.max[0], 0) +
           " Pa s)" + (s.description().empty() ? "" : ": " + s.description());
  auto ranges = [](const core::FlowInputRanges& q) {
    auto range = [&](int d, int digits, const char* unit) {
      return q.varies[d] ? fixed(q.min[d], digits) + "-" + fixed(q.max[d], digits) + unit
                         : fixed(q.min[d], digits) + unit + " only";
    };
    return range(0, 1, " Pa s") + ", " + range(1, 0, " kg/m3") + ", " + range(2, 1, " Pa");
  };
  // the sampled ranges, one entry per set of outputs that share them
  static const char* const kTimes[] = {"t500", "t200", "t400", "level-off"};
  std::vector<std::pair<std::string, std::string>> groups;  // {outputs, ranges}
  for (int k = 0; k < core::kFlowOutputs; ++k) {
    const auto& o = s.outputRanges()[static_cast<std::size_t>(k)];
    if (!o) continue;
    const std::string text = ranges(*o);
    auto g =
        std::find_if(groups.begin(), groups.end(), [&](const auto& e) { return e.second == text; });
    if (g == groups.end())
      groups.push_back({kTimes[k], text});
    else
      g->first += std::string(", ") + kTimes[k];
  }
  std::string sampled;
  if (groups.size() <= 1)
    sampled = "its " + (groups.empty() ? ranges(r) : groups[0].second);
  else
    for (const auto& [outs, text] : groups)
      sampled += (sampled.empty() ? "" : "; ") + outs + ": " + text;
  return "Predicted flow times (± one sd of a new run) by " + flow.model + " fitted to " +
         s.source() + " at each mix's viscosity and density and " + fixed(flow.yield_stress_pa, 1) +
         " Pa yield stress (* = extrapolated beyond the sampled " + sampled + ")" +
         (s.description().empty() ? "" : ": " + s.description());
}

}  // namespace

std::string mixTableCsv(const std::vector<GradeRun>& runs) {
  std::vector<std::string> constituents;
  for (const auto& g : runs)
    for (const auto& m : g.result.mixes)
      for (const auto& [n, v] : m.kg_per_m3)
        if (std::find(constituents.begin(), constituents.end(), n) == constituents.end())
          constituents.push_back(n);
  std::vector<std::string> header = {"grade", "mix"};
  for (const auto& c : constituents) header.push_back(c + "_kg_m3");
  for (const char* h : {"steel_fibre_kg_m3",
                        "volume_m3",
                        "superplasticiser_to_water",
                        "water_to_binder",
                        "water_to_cement",
                        "paste_to_solids",
                        "plastic_viscosity_without_fibres_pa_s",
                        "plastic_viscosity_pa_s",
                        "target_viscosity_pa_s",
                        "error_pct",
                        "t500_s",
                        "t200_s",
                        "t400_s",
                        "level_off_s",
                        "extrapolated",
                        "table",
                        "classes",
                        "cube_strength_mpa",
                        "cube_strength_uncertainty_mpa",
                        "cylinder_strength_mpa",
                        "cylinder_strength_uncertainty_mpa",
                        "strength_class",
                        "strength_model",
                        "t500_sd_s",
                        "t200_sd_s",
                        "t400_sd_s",
                        "level_off_sd_s",
                        "flow_model",
                        "extrapolated_inputs",
                        "extrapolated_outputs"})
    header.push_back(h);
  TextTable t(header);
  for (const auto& g : runs) {
    int k = 1;
    for (const auto& m : g.result.mixes) {
      std::vector<std::string> row = {g.request.grade.id, std::to_string(k++)};
      for (const auto& c : constituents) {
        std::string cell;
        for (const auto& [n, v] : m.kg_per_m3)
          if (n == c) cell = fixed(v, 2);
        row.push_back(cell);
      }
      row.push_back(fixed(m.recipe.fibres ? m.recipe.fibres->massKgPerM3() : 0.0, 2));
      row.push_back(fixed(m.volume_m3, 5));
      row.push_back(fixed(m.superplasticiser_to_water, 4));
      row.push_back(fixed(m.water_to_binder, 4));
      row.push_back(fixed(m.water_to_cement, 4));
      row.push_back(fixed(m.paste_to_solids, 4));
      row.push_back(fixed(m.plastic_viscosity_without_fibres_pa_s, 3));
      row.push_back(fixed(m.plastic_viscosity_pa_s, 3));
      row.push_back(fixed(m.target_viscosity_pa_s, 3));
      row.push_back(fixed(std::abs(m.error_pct) < 0.0005 ? 0.0 : m.error_pct, 3));
      row.push_back(csvNumber(m.predicted.t500_s, 3));
      row.push_back(csvNumber(m.predicted.t200_s, 3));
      row.push_back(csvNumber(m.predicted.t400_s, 3));
      row.push_back(csvNumber(m.predicted.level_off_s, 3));
      row.push_back(m.predicted.extrapolated ? "true" : "false");
      row.push_back(m.predicted.table);
      std::string cls;
      for (const auto& [f, c] : m.classes.asMap()) cls += (cls.empty() ? "" : " ") + c;
      row.push_back(cls);
      const auto& st = m.strength;
      row.push_back(st ? fixed(st->cube_strength_mpa, 2) : std::string());
      row.push_back(st ? fixed(st->cube_strength_uncertainty_mpa, 2) : std::string());
      row.push_back(st ? fixed(st->cylinder_strength_mpa, 2) : std::string());
      row.push_back(st ? fixed(st->cylinder_strength_uncertainty_mpa, 2) : std::string());
      row.push_back(st ? st->strength_class.value_or("") : std::string());
      row.push_back(st ? st->model : std::string());
      row.push_back(csvNumber(m.predicted.t500_sd_s, 3));
      row.push_back(csvNumber(m.predicted.t200_sd_s, 3));
      row.push_back(csvNumber(m.predicted.t400_sd_s, 3));
      row.push_back(csvNumber(m.predicted.level_off_sd_s, 3));
      row.push_back(m.predicted.model);
      std::string ext;
      for (const auto& e : m.predicted.extrapolated_inputs) ext += (ext.empty() ? "" : " ") + e;
      row.push_back(ext);
      std::string outs;
      for (const auto& e : m.predicted.extrapolated_outputs) outs += (outs.empty() ? "" : " ") + e;
      row.push_back(outs);
      t.addRow(row);
    }
  }
  return t.csv();
}

void setupMixTableCommand(CLI::App& parent, AppContext& ctx) {
  auto o = std::make_shared<MixTableCommandOptions>();
  auto* cmd = parent.add_subcommand("mix-table",
                                    "Typical-mix tables per strength grade (design search, "
                                    "predicted flow times, EN 206 classes)");
  cmd->add_option("--grades", o->grades, "Strength grades (comma list)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--count", o->count, "Mixes per grade")
      ->capture_default_str()
      ->check(checks::integerRange(1, 20));
  cmd->add_option("--format", o->format, "text, csv, json or markdown")
      ->capture_default_str()
      ->check(CLI::IsMember({"text", "csv", "json", "markdown"}));
  cmd->add_option("--objective", o->objective, "Objective of the design search")
      ->capture_default_str()
      ->check(CLI::IsMember({"closest", "min-cement", "min-cost", "min-co2"}));
  addFlowSourceOptions(*cmd, o->flow);
  cmd->callback([o, &ctx] { runMixTable(*o, ctx); });
}

MixTableRun runMixTableSearch(const MixTableCommandOptions& o, const AppContext& ctx,
                              const Database& db) {
  MixTableRun mt;
  std::vector<GradeRun>& runs = mt.grades;
  // Resolve every grade first: a typo fails before any work is done.
  for (const auto& g : o.grades) {
    DesignCommandOptions d;
    d.grade = g;
    d.count = o.count;
    d.objective = o.objective;
    d.flow = o.flow;
    core::DesignRequest rq = makeDesignRequest(d, ctx, db);
    const bool seen = std::any_of(runs.begin(), runs.end(), [&](const GradeRun& r) {
      return r.request.grade.id == rq.grade.id;
    });
    if (seen) {
      printWarning(ctx, "--grades: grade " + rq.grade.id + " (" + g +
                            ") is given more than once; it is listed once");
      continue;
    }
    runs.push_back({std::move(rq), {}});
  }
  for (auto& run : runs) {
    run.result = core::designMixes(run.request);
    if (!run.result.feasible || run.result.mixes.empty())
      mt.failures.push_back(infeasibleMessage(run.result, run.request));
  }
  mt.flow = &loadFlowSource(o.flow, ctx, db);
  return mt;
}

ordered_json mixTableJson(const MixTableRun& mt, const MixTableCommandOptions& o) {
  const core::FlowTimeSurrogate& surrogate = *mt.flow->surrogate;
  ordered_json j;
  j["correlation_table"] = {{"name", surrogate.source()}, {"source", surrogate.description()}};
  if (!o.flow.tables.empty() || mt.flow->model != "monotone")
    j["flow_source"] = flowSourceJson(*mt.flow);
  j["count"] = o.count;
  ordered_json grades = ordered_json::array();
  for (const auto& run : mt.grades) {
    DesignCommandOptions d;
    d.grade = run.request.grade.id;
    d.count = o.count;
    d.objective = o.objective;
    d.flow = o.flow;
    grades.push_back(designResultJson(run.result, run.request, designInputsJson(d, run.request)));
  }
  j["grades"] = grades;
  return j;
}

void runMixTable(const MixTableCommandOptions& o, const AppContext& ctx) {
  auto db = openProjectDatabase(ctx);
  const MixTableRun mt = runMixTableSearch(o, ctx, *db);
  const std::vector<GradeRun>& runs = mt.grades;
  const std::vector<std::string>& failures = mt.failures;

  if (o.format == "json") {
    std::cout << mixTableJson(mt, o).dump(2) << "\n";
  } else if (o.format == "csv") {
    std::cout << mixTableCsv(runs);
  } else {
    const bool md = o.format == "markdown";
    for (const auto& run : runs) {
      const core::Grade& g = run.request.grade;
      std::string title =
          "Grade " + g.id + " (" + fixed(g.cube_strength_mpa, 0) + " MPa" +
          (g.strength_class ? ", " + *g.strength_class : std::string()) + "): w/b " +
          fixed(g.water_to_binder, 2) + ", SP/w " + fixed(g.superplasticiser_to_water, 3) +
          ", target " +
          fixed(run.request.target_viscosity_pa_s.value_or(g.target_viscosity_pa_s), 2) +
          " Pa s without fibres, reference " + g.reference_mix;
      std::cout << (md ? "### " : "") << title << "\n\n";
      if (run.result.mixes.empty()) {
        std::cout << "infeasible: " << infeasibleMessage(run.result, run.request) << "\n\n";
        continue;
      }
      const TextTable t = designTable(run.result);
      std::cout << (md ? t.markdown() : t.str()) << "\n";
    }
    std::cout << flowFootnote(*mt.flow) << "\n";
  }
  if (!failures.empty()) {
    std::string msg;
    for (const auto& f : failures) msg += (msg.empty() ? "" : "\n") + f;
    throw core::CommandFailed(msg, core::ExitCode::Infeasible);
  }
}

}  // namespace sccmix::app

#include "TablesFitCommand.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "Database.h"
#include "FlowSource.h"
#include "TextTable.h"
#include "core/Errors.h"
#include "core/FlowTimeSurrogate.h"

namespace sccmix::app {

using nlohmann::ordered_json;

namespace {

std::vector<std::string> modelsOf(const std::string& choice,
                                  const std::vector<core::CorrelationTable>& tables) {
  if (choice == "both") return {"gp", "quadratic"};
  if (choice == "all") {
    std::vector<std::string> m = {"gp", "quadratic"};
    if (tables.size() == 1 && core::isOneFamily(tables.front())) m.push_back("monotone");
    return m;
  }
  return {choice};
}

ordered_json fitJson(const core::FlowTimeSurrogate& s) {
  ordered_json outputs;
  for (int k = 0; k < core::kFlowOutputs; ++k) {
    const core::OutputFit& f = s.fits()[static_cast<std::size_t>(k)];
    ordered_json o;
    o["fitted"] = f.fitted;
    o["rows"] = f.rows;
    ordered_json p = ordered_json::object();
    for (const auto& [name, v] : f.parameters) p[name] = v;
    o["parameters"] = p;
    o["log_marginal_likelihood"] =
        f.log_marginal_likelihood ? ordered_json(*f.log_marginal_likelihood) : ordered_json();
    o["loo"] = {{"rows", f.loo.rows},
                {"rms_s", f.loo.rms_s},
                {"max_abs_s", f.loo.max_abs_s},
                {"rms_pct", f.loo.rms_pct},
                {"max_abs_pct", f.loo.max_abs_pct},
                {"closed_form", f.loo.closed_form}};
    outputs[core::flowOutputNames()[k]] = o;
  }
  return outputs;
}

ordered_json inputsJson(const core::FlowInputRanges& r) {
  ordered_json j;
  for (int d = 0; d < core::kFlowInputs; ++d)
    j[core::flowInputNames()[d]] = {
        {"min", r.min[d]}, {"max", r.max[d]}, {"varies", static_cast<bool>(r.varies[d])}};
  return j;
}

void printFit(const std::string& model, const core::FlowTimeSurrogate& s) {
  std::cout << "\n" << model << ":\n";
  TextTable t({"output", "rows", "LOO RMS (s)", "LOO max (s)", "LOO RMS (%)", "LOO max (%)"});
  for (int k = 0; k < core::kFlowOutputs; ++k) {
    const core::OutputFit& f = s.fits()[static_cast<std::size_t>(k)];
    if (!f.fitted) {
      t.addRow({core::flowOutputNames()[k], "0", "-", "-", "-", "-"});
      continue;
    }
    const bool loo = f.loo.rows > 0;
    t.addRow({core::flowOutputNames()[k], std::to_string(f.rows), loo ? fixed(f.loo.rms_s, 4) : "-",
              loo ? fixed(f.loo.max_abs_s, 4) : "-", loo ? fixed(f.loo.rms_pct, 2) : "-",
              loo ? fixed(f.loo.max_abs_pct, 2) : "-"});
  }
  std::cout << t.str();
  for (int k = 0; k < core::kFlowOutputs; ++k) {
    const core::OutputFit& f = s.fits()[static_cast<std::size_t>(k)];
    if (!f.fitted) continue;
    std::cout << "  " << core::flowOutputNames()[k] << ":";
    for (const auto& [name, v] : f.parameters)
      std::cout << " " << name << " " << core::formatNumber(v);
    if (f.log_marginal_likelihood)
      std::cout << " log_marginal_likelihood " << core::formatNumber(*f.log_marginal_likelihood);
    std::cout << "\n";
  }
}

}  // namespace

void runTablesFit(const TablesFitOptions& o, const AppContext& ctx) {
  auto db = openProjectDatabase(ctx, DbUse::Read);
  std::vector<core::CorrelationTable> tables;
  for (const auto& n : o.tables) tables.push_back(loadNamedTable(n, ctx, *db));
  const core::FlowTimeSamples samples = core::samplesFromTables(tables);
  ordered_json j;
  ordered_json tj = ordered_json::array();
  for (const auto& t : tables)
    tj.push_back(
        {{"name", t.name}, {"source", t.source}, {"rows", t.plastic_viscosity_pa_s.size()}});
  j["tables"] = tj;
  j["rows"] = samples.x.size();
  j["inputs"] = inputsJson(core::inputRanges(samples.x));
  ordered_json models = ordered_json::array();
  std::vector<std::pair<std::string, std::unique_ptr<core::FlowTimeSurrogate>>> fits;
  for (const std::string& m : modelsOf(o.model, tables)) {
    auto s = core::makeFlowTimeSurrogate(m, tables);
    models.push_back({{"model", m}, {"outputs", fitJson(*s)}});
    fits.emplace_back(m, std::move(s));
  }
  j["models"] = models;
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "tables " << samples.source << ": " << samples.x.size() << " rows";
  const core::FlowInputRanges r = core::inputRanges(samples.x);
  for (int d = 0; d < core::kFlowInputs; ++d)
    std::cout << (d ? ", " : "; ") << core::flowInputNames()[d] << " "
              << (r.varies[d] ? core::formatNumber(r.min[d]) + "-" + core::formatNumber(r.max[d])
                              : core::formatNumber(r.min[d]) + " (fixed: dropped)");
  std::cout << "\n";
  for (const auto& [m, s] : fits) printFit(m, *s);
  std::cout << "\nLOO: each row predicted from the others (gp, quadratic: closed form at the "
               "fitted hyperparameters; monotone: by interpolating the others)\n";
}

void setupTablesFitCommand(CLI::App& tables, AppContext& ctx) {
  auto o = std::make_shared<TablesFitOptions>();
  auto* fit = tables.add_subcommand(
      "fit", "Fit the flow-time surrogates to tables and report their leave-one-out errors");
  fit->add_option("NAME", o->tables,
                  "Tables: names in the project database or data/tables/, or files")
      ->required();
  fit->add_option("--model", o->model, "gp, quadratic, monotone, both (gp and quadratic) or all")
      ->check(CLI::IsMember({"gp", "quadratic", "monotone", "both", "all"}))
      ->capture_default_str();
  fit->add_flag("--json", o->json, "JSON output");
  fit->callback([o, &ctx] { runTablesFit(*o, ctx); });
}

}  // namespace sccmix::app

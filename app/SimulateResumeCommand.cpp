#include "SimulateResumeCommand.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "Checkpoint.h"
#include "Commands.h"
#include "Database.h"
#include "DbCommand.h"
#include "core/Errors.h"

namespace sccmix::app {

void setupSimulateResumeCommand(CLI::App& simulate, AppContext& ctx) {
  auto o = std::make_shared<SimulateResumeOptions>();
  auto* cmd = simulate.add_subcommand(
      "resume", "Continue a checkpointed run from its last checkpoint (--checkpoint-dir)");
  cmd->add_option("WHERE", o->what, "The run's checkpoint directory, or run:N")->required();
  cmd->callback([o, &ctx] { runSimulateResume(*o, ctx); });
}

namespace {

/// The checkpoint directory of `what`: itself, or the one run:N was started with.
std::string checkpointDir(const std::string& what, const AppContext& ctx) {
  if (!looksLikeDbRef(what)) return what;
  const auto ref = parseDbRef(what, "run");
  if (!ref || ref->kind != "run")
    throw core::UsageError(what + ": give a run (run:N) or a directory");
  const auto run = openProjectDatabase(ctx, DbUse::Read)->simulationRun(ref->id);
  if (!run) throw core::FileError(what + ": no such run in " + ctx.dbPath());
  const auto params = nlohmann::json::parse(run->parameters_json, nullptr, false);
  if (!params.is_object() || !params.contains("checkpoint_dir") ||
      !params["checkpoint_dir"].is_string())
    throw core::FileError(what + " was not run with --checkpoint-dir: nothing to resume from");
  return params["checkpoint_dir"].get<std::string>();
}

}  // namespace

void runSimulateResume(const SimulateResumeOptions& o, const AppContext& ctx) {
  const std::string dir = checkpointDir(o.what, ctx);
  const Checkpoint c = readCheckpoint(dir);
  const auto& args = c.header.command_line;
  if (args.size() < 3 || args[0] != "simulate" || args[1] != c.header.scene)
    throw core::FileError("cannot resume from checkpoint " + dir +
                          ": its command line is not a simulate " + c.header.scene + " run");
  auto run = std::make_shared<ResumedRun>();
  run->state = c.state;
  run->recipe = c.header.recipe;
  run->run_id = c.header.run_id;
  run->time_s = c.header.time_s;
  run->checkpoint_dir = dir;
  // The run's own command line, read by the same commands as main's, in a context of this
  // invocation's global options; the run starts from the checkpoint.
  AppContext again(ctx.options());
  again.setCommandLine(args);
  again.setResumedRun(run);
  CLI::App cli{"sccmix"};
  setupCommands(cli, again);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    cli.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw core::FileError("cannot resume from checkpoint " + dir + ": its command line (" +
                          args[1] + " ...) no longer parses: " + e.what());
  }
}

}  // namespace sccmix::app

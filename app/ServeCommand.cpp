#include "ServeCommand.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "DataFiles.h"
#include "Database.h"
#include "OptionChecks.h"
#include "SimDefaults.h"
#include "SimulateCommon.h"
#include "StrengthModelFile.h"
#include "Warnings.h"
#include "core/Errors.h"
#include "serve/Server.h"

extern char** environ;

namespace sccmix::app {

namespace fs = std::filesystem;

namespace {

/// Reads everything the handlers read, once, before they run on several threads.
void loadData(const AppContext& ctx) {
  ctx.dataDir();
  ctx.materials();
  ctx.pasteModel();
  loadGrades(ctx);
  loadClassRules(ctx);
  findStrengthModels(ctx);
  loadSimDefaults(ctx);
  simDefaultsForHelp();
  openProjectDatabase(ctx);  // created, migrated and seeded now, not by the first request
}

/// A directory of the server's own (the recipes of the runs), removed when it goes.
struct WorkDir {
  std::string path;
  WorkDir() {
    const char* base = std::getenv("TMPDIR");
    std::string templ = std::string(base && *base ? base : "/tmp") + "/sccmix-serve-XXXXXX";
    if (!::mkdtemp(templ.data()))
      throw core::FileError("cannot make a temporary directory " + templ);
    path = templ;
  }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

void openBrowser(const std::string& url, const AppContext& ctx) {
  std::vector<std::string> args = {"xdg-open", url};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawnp(&pid, "xdg-open", nullptr, nullptr, argv.data(), environ) != 0) {
    printWarning(ctx, "--open: cannot start xdg-open; open " + url + " in a browser");
    return;
  }
  std::thread([pid] {
    int status = 0;
    ::waitpid(pid, &status, 0);
  }).detach();
}

bool isLoopback(const std::string& a) {
  return a == "127.0.0.1" || a == "localhost" || a == "::1";
}

}  // namespace

void setupServeCommand(CLI::App& parent, AppContext& ctx) {
  auto o = std::make_shared<ServeCommandOptions>();
  auto* cmd = parent.add_subcommand(
      "serve",
      "The whole tool in the browser: a server on this machine (127.0.0.1) with the "
      "pages Recipe, Design, Mix table, Simulations and Project");
  cmd->add_option("--port", o->port, "TCP port (0: a free one)")
      ->capture_default_str()
      ->check(checks::integerRange(0, 65535));
  cmd->add_option("--listen", o->listen,
                  "Address to listen on; another than 127.0.0.1 is reachable from the network "
                  "(unsafe: docs/serve.md)")
      ->capture_default_str();
  cmd->add_flag("--open", o->open, "Open the address in the default browser (xdg-open)");
  cmd->add_option("--max-queued", o->max_queued,
                  "Simulations that may wait for the running one; more are refused (HTTP 429)")
      ->capture_default_str()
      ->check(checks::integerRange(1, 100));
  cmd->callback([o, &ctx] { runServe(*o, ctx); });
}

void runServe(const ServeCommandOptions& o, const AppContext& ctx) {
  loadData(ctx);
  WorkDir work;
  serve::ServerOptions so;
  so.listen = o.listen;
  so.port = o.port;
  so.max_queued = static_cast<std::size_t>(o.max_queued);
  so.exe = fs::read_symlink("/proc/self/exe").string();
  so.global = {"--db", fs::absolute(ctx.dbPath()).string(), "--data-dir",
               fs::absolute(ctx.dataDir()).string()};
  so.work_dir = work.path;
  std::signal(SIGPIPE, SIG_IGN);  // a client that goes away is no reason to stop
  serve::Server server(ctx, so);
  server.bind();
  StopSignals signals;
  std::atomic<bool> ended{false};
  std::thread http([&server, &ended] {
    server.serve();
    ended = true;
  });
  std::cout << "sccmix serve: " << server.url() << " (project database " << ctx.dbPath() << ")\n"
            << "token: " << server.token()
            << " (the X-Sccmix-Token header of every request that changes state)\n"
            << "Ctrl-C stops the server." << std::endl;
  if (!isLoopback(o.listen))
    printWarning(ctx, "--listen " + o.listen +
                          ": the server is reachable from the network; anyone who reaches it "
                          "and learns the token can run and delete things (docs/serve.md)");
  if (o.open) openBrowser(server.url(), ctx);
  while (stopSignal() == 0 && !ended) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const int sig = stopSignal() != 0 ? stopSignal() : SIGTERM;
  if (!ctx.options().quiet)
    std::cerr << "sccmix serve: stopping (" << (sig == SIGINT ? "SIGINT" : "SIGTERM")
              << "); a running simulation is stored first\n";
  server.stop(sig);
  http.join();
}

}  // namespace sccmix::app

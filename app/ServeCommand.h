#pragma once
// `sccmix serve [--port 8080] [--listen 127.0.0.1] [--open] [--max-queued 8]`
//
// The whole tool in the browser (docs/serve.md): an HTTP server (serve/Server.h) on this
// machine that serves one web application, compiled into the binary, with the pages Recipe,
// Design, Mix table, Simulations and Project, and the JSON API under /api/ they use. It
// prints its address and its per-launch token; --open opens the address in the default
// browser (xdg-open). Ctrl-C or SIGTERM stops it: a running simulation gets the same signal
// and is stored as the CLI stores an interrupted run, then the server ends (exit 0).
// --listen another address than 127.0.0.1 makes the server reachable from the network:
// unsafe (docs/serve.md, "Security").
#include <CLI/CLI.hpp>
#include <string>

#include "AppContext.h"

namespace sccmix::app {

struct ServeCommandOptions {
  int port = 8080;
  std::string listen = "127.0.0.1";
  bool open = false;
  int max_queued = 8;
};

void setupServeCommand(CLI::App& parent, AppContext& ctx);
void runServe(const ServeCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app

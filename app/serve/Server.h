#pragma once
// The HTTP server of `sccmix serve` (cpp-httplib): the security checks of every request
// (serve/Security.h) before it is routed, the web application's files, the JSON API
// (serve/Api.h) and the simulation queue.
#include <httplib.h>

#include <memory>
#include <string>
#include <vector>

#include "AppContext.h"
#include "serve/ApiSupport.h"
#include "serve/Security.h"
#include "serve/SimulationQueue.h"

namespace sccmix::app::serve {

struct ServerOptions {
  std::string listen = "127.0.0.1";
  int port = 8080;  ///< 0: a free port the kernel chooses
  std::size_t max_queued = 8;
  std::string exe;                  ///< sccmix itself, for the simulations
  std::vector<std::string> global;  ///< the simulations' global options (--db, --data-dir)
  std::string work_dir;             ///< the server's own directory (the runs' recipes)
};

class Server {
 public:
  /// `app` must have its data loaded (the handlers only read it, from several threads).
  Server(const AppContext& app, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds the address; returns the port. Throws core::FileError when it cannot.
  int bind();
  /// Serves until stop() (blocks).
  void serve();
  /// Stops the simulations (the running one gets `signal` and is stored), then the server.
  void stop(int signal);
  bool running() const { return http_.is_running(); }

  const std::string& token() const { return token_; }
  std::string url() const;

 private:
  void addSecurity();
  void addAssets();

  const AppContext& app_;
  ServerOptions options_;
  std::string token_;
  Origins origins_;
  SimulationQueue queue_;
  ServeContext ctx_;
  httplib::Server http_;
  int socket_ = -1;  ///< the listening socket (its backlog is widened once bound)
};

}  // namespace sccmix::app::serve

#include "serve/Server.h"

#include <sys/socket.h>

#include "core/Errors.h"
#include "serve/Api.h"
#include "serve/Assets.h"

namespace sccmix::app::serve {

using nlohmann::ordered_json;
using HandlerResponse = httplib::Server::HandlerResponse;

namespace {

/// The web application's policy: its own files only; the reports it shows in a frame are
/// served from the same origin.
constexpr const char* kAppPolicy =
    "default-src 'self'; img-src 'self' data:; style-src 'self'; script-src 'self'; "
    "frame-src 'self'; connect-src 'self'; base-uri 'none'; form-action 'self'; "
    "frame-ancestors 'self'";

/// Threads that serve requests, and connections that may wait to be accepted.
constexpr std::size_t kThreads = 24;
constexpr int kBacklog = 64;

/// The placeholder of index.html that the token replaces.
constexpr const char* kTokenPlaceholder = "{{SCCMIX_TOKEN}}";

HandlerResponse refuse(httplib::Response& res, int status, const std::string& message) {
  sendJson(res, HttpError(status, message).body(), status);
  return HandlerResponse::Handled;
}

}  // namespace

Server::Server(const AppContext& app, ServerOptions options)
    : app_(app),
      options_(std::move(options)),
      token_(makeToken()),
      origins_{options_.listen, options_.port},
      queue_(options_.exe, options_.global, options_.work_dir, options_.max_queued),
      ctx_{app_, queue_} {
  http_.set_payload_max_length(kMaxBodyBytes);
  // A connection holds a thread while it is kept alive: a browser opens up to 6, and a
  // user's scripts a few more.
  http_.new_task_queue = [] { return new httplib::ThreadPool(kThreads); };
  // SO_REUSEADDR only: cpp-httplib's default adds SO_REUSEPORT, with which a second server
  // (another sccmix serve, or another program of the user) could bind the same port and take
  // a share of the connections.
  http_.set_socket_options([this](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    socket_ = sock;
  });
  addSecurity();
  addAssets();
  addRecipeApi(http_, ctx_);
  addDesignApi(http_, ctx_);
  addSimulationApi(http_, ctx_);
  addProjectApi(http_, ctx_);
}

Server::~Server() {
  stop(SIGTERM);
}

void Server::addSecurity() {
  http_.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("Referrer-Policy", "no-referrer");
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Frame-Options", "SAMEORIGIN");
    const std::string host = req.get_header_value("Host");
    if (!origins_.hostAllowed(host))
      return refuse(res, 403,
                    "Host \"" + host + "\" is not this server's (" + options_.listen + ":" +
                        std::to_string(origins_.port) +
                        "): refused, as a page of another site would send it");
    const std::string origin = req.get_header_value("Origin");
    if (!origins_.originAllowed(origin))
      return refuse(res, 403, "Origin \"" + origin + "\" is another site's: refused");
    if (changesState(req.method) && !tokenMatches(req.get_header_value(kTokenHeader), token_))
      return refuse(res, 403,
                    std::string("missing or wrong ") + kTokenHeader +
                        ": a request that changes state carries the token that `sccmix serve` "
                        "printed when it started (the page has it)");
    return HandlerResponse::Unhandled;
  });
  http_.set_error_handler(httplib::Server::HandlerWithResponse(
      [](const httplib::Request& req, httplib::Response& res) -> HandlerResponse {
        if (!res.body.empty()) return HandlerResponse::Unhandled;  // the API's own JSON
        if (res.status == 413)
          return refuse(res, 413,
                        "the request body is larger than " + std::to_string(kMaxBodyBytes) +
                            " bytes, the limit of this server");
        if (res.status == 404) return refuse(res, 404, "no page or endpoint " + req.path);
        if (res.status == 400)
          return refuse(res, 400,
                        "a malformed request (a POST or DELETE carries a Content-Length: send {} "
                        "as its body when it has nothing to say)");
        return refuse(res, res.status, "HTTP " + std::to_string(res.status));
      }));
  http_.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "unknown";
        try {
          std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        refuse(res, 500, "internal error: " + what);
      });
}

void Server::addAssets() {
  auto serveAsset = [this](const httplib::Request& req, httplib::Response& res) {
    const Asset* a = findAsset(req.path);
    if (!a) {
      refuse(res, 404, "no page or endpoint " + req.path);
      return;
    }
    std::string body(reinterpret_cast<const char*>(a->data), a->size);
    if (std::string(a->path) == "/index.html")
      for (auto at = body.find(kTokenPlaceholder); at != std::string::npos;
           at = body.find(kTokenPlaceholder))
        body.replace(at, std::string(kTokenPlaceholder).size(), token_);
    res.set_header("Content-Security-Policy", kAppPolicy);
    res.set_content(body, contentType(a->path));
  };
  http_.Get("/", serveAsset);
  http_.Get(R"(/[A-Za-z0-9_-]+\.(html|css|js|svg))", serveAsset);
}

int Server::bind() {
  int port = options_.port;
  if (port == 0) {
    port = http_.bind_to_any_port(options_.listen);
  } else if (!http_.bind_to_port(options_.listen, port)) {
    port = -1;
  }
  if (port <= 0)
    throw core::FileError("cannot listen on " + options_.listen + ":" +
                          std::to_string(options_.port) +
                          " (is another server there? give --port)");
  // cpp-httplib listens with a backlog of 5: a burst of new connections (a browser opens
  // 6 at once) would have the others' SYNs dropped and retried a second later.
  if (socket_ >= 0) ::listen(socket_, kBacklog);
  origins_.port = port;
  return port;
}

void Server::serve() {
  http_.listen_after_bind();
}

void Server::stop(int signal) {
  queue_.stop(signal);
  http_.stop();
}

std::string Server::url() const {
  const std::string host = options_.listen.find(':') != std::string::npos
                               ? "[" + options_.listen + "]"
                               : options_.listen;
  return "http://" + host + ":" + std::to_string(origins_.port) + "/";
}

}  // namespace sccmix::app::serve

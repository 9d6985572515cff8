#pragma once
// The security of a server on the user's own machine (docs/serve.md, "Security"):
//  * it listens on 127.0.0.1 unless --listen names another address;
//  * a request whose Host is not the server's own address is refused (DNS rebinding: a
//    web page of another site whose name is made to resolve to 127.0.0.1);
//  * a request whose Origin is another site is refused (cross-site requests);
//  * every request that changes state (POST, PUT, PATCH, DELETE) carries the per-launch
//    token in the X-Sccmix-Token header: a page of another site cannot read it, and a
//    custom header cannot be sent cross-site without a CORS preflight that this server
//    never answers;
//  * request bodies are limited to kMaxBodyBytes.
#include <cstddef>
#include <string>

namespace sccmix::app::serve {

/// The largest request body, bytes: a recipe is a few kB and a design request less; 1 MiB
/// leaves room for any recipe while a runaway client cannot fill the memory.
inline constexpr std::size_t kMaxBodyBytes = 1u << 20;

/// The header that carries the token.
inline constexpr const char* kTokenHeader = "X-Sccmix-Token";

/// 128 random bits from the kernel (/dev/urandom) as 32 hex digits.
std::string makeToken();

/// The addresses the server answers to.
struct Origins {
  std::string listen;  ///< the bound address: 127.0.0.1 by default
  int port = 0;

  /// Whether a Host header names this server: 127.0.0.1, localhost or [::1] (or the
  /// --listen address), with the server's port.
  bool hostAllowed(const std::string& host) const;
  /// Whether an Origin header is this server's own (http://HOST with an allowed HOST); an
  /// absent Origin (a script, curl, a same-origin GET) passes.
  bool originAllowed(const std::string& origin) const;
};

/// Whether the method changes state (every method but GET, HEAD and OPTIONS).
bool changesState(const std::string& method);

/// Compares in time independent of where the strings differ.
bool tokenMatches(const std::string& given, const std::string& token);

}  // namespace sccmix::app::serve

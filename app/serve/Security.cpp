#include "serve/Security.h"

#include <array>
#include <cstdio>
#include <fstream>

#include "core/Errors.h"

namespace sccmix::app::serve {

std::string makeToken() {
  std::array<unsigned char, 16> bytes{};
  std::ifstream f("/dev/urandom", std::ios::binary);
  f.read(reinterpret_cast<char*>(bytes.data()), bytes.size());
  if (!f) throw core::FileError("cannot read /dev/urandom for the server's token");
  std::string hex;
  char buf[3];
  for (unsigned char b : bytes) {
    std::snprintf(buf, sizeof buf, "%02x", b);
    hex += buf;
  }
  return hex;
}

bool Origins::hostAllowed(const std::string& host) const {
  const std::string p = ":" + std::to_string(port);
  for (const std::string& name :
       {std::string("127.0.0.1"), std::string("localhost"), std::string("[::1]"), listen})
    if (!name.empty() && host == name + p) return true;
  return false;
}

bool Origins::originAllowed(const std::string& origin) const {
  if (origin.empty()) return true;
  const std::string scheme = "http://";
  return origin.rfind(scheme, 0) == 0 && hostAllowed(origin.substr(scheme.size()));
}

bool changesState(const std::string& method) {
  return method != "GET" && method != "HEAD" && method != "OPTIONS";
}

bool tokenMatches(const std::string& given, const std::string& token) {
  if (given.size() != token.size() || token.empty()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < token.size(); ++i)
    diff |= static_cast<unsigned char>(given[i] ^ token[i]);
  return diff == 0;
}

}  // namespace sccmix::app::serve

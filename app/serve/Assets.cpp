#include "serve/Assets.h"

namespace sccmix::app::serve {

const Asset* findAsset(const std::string& path) {
  const std::string p = path == "/" ? "/index.html" : path;
  for (const Asset& a : assets())
    if (p == a.path) return &a;
  return nullptr;
}

std::string contentType(const std::string& path) {
  auto ends = [&](const std::string& ext) {
    return path.size() >= ext.size() &&
           path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".json")) return "application/json";
  return "application/octet-stream";
}

}  // namespace sccmix::app::serve

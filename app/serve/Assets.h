#pragma once
// The web application's files (app/serve/web/), compiled into the binary at build time
// (app/serve/EmbedFiles.cmake): no file is read at run time, nothing comes from a network.
#include <cstddef>
#include <string>
#include <vector>

namespace sccmix::app::serve {

struct Asset {
  const char* path;  ///< "/index.html", "/app.js", ...
  const unsigned char* data;
  std::size_t size;
};

/// Every file, as the generated table lists them.
const std::vector<Asset>& assets();

/// The file of a request path ("/" is "/index.html"); nullptr when there is none.
const Asset* findAsset(const std::string& path);

/// The Content-Type of a path, by its extension.
std::string contentType(const std::string& path);

}  // namespace sccmix::app::serve

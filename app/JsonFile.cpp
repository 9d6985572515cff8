#include "JsonFile.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "AppContext.h"

namespace sccmix::app {

std::string readTextFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw core::FileError("cannot open " + what + " " + path + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    throw core::FileError("cannot open " + what + " " + path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw core::FileError("cannot open " + what + " " + path + ": permission denied or unreadable");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset: turn it into line and column.
    const size_t offset = std::min(e.byte == 0 ? size_t{0} : e.byte - 1, text.size());
    size_t line = 1, column = 1;
    for (size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string detail = e.what();
    if (auto pos = detail.find("syntax error"); pos != std::string::npos)
      detail = detail.substr(pos);
    throw core::UsageError("cannot parse " + source + ": line " + std::to_string(line) +
                           ", column " + std::to_string(column) + ": " + detail);
  }
}

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
  return parseJsonText(readTextFile(path, what), what + " " + path);
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw core::FileError("cannot write " + path + ": cannot create " + tmp);
    out << text;
    out.flush();
    if (!out) throw core::FileError("cannot write " + path + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw core::FileError("cannot write " + path + ": " + ec.message());
  }
}

}  // namespace sccmix::app

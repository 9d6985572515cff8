#include "JsonFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace sccmix::app {

namespace fs = std::filesystem;

namespace {

/// Line and column (from 1) of a byte offset in text.
std::string position(const std::string& text, size_t offset) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// Walks JSON text once for what nlohmann's parser accepts silently or fails
/// on badly (see parseJsonText). Syntax errors are left to the parser.
class JsonGuard {
 public:
  JsonGuard(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  void run() {
    for (size_t i = 0; i < text_.size();) {
      const char c = text_[i];
      if (c == '"') {
        i = string(i);
      } else if (c == '{' || c == '[') {
        if (static_cast<int>(frames_.size()) >= kMaxJsonDepth)
          fail(i, "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        frames_.push_back({c == '{', c == '{', {}});
        ++i;
      } else if (c == '}' || c == ']') {
        if (!frames_.empty()) frames_.pop_back();
        ++i;
      } else if (c == ',') {
        if (!frames_.empty() && frames_.back().object) frames_.back().expectKey = true;
        ++i;
      } else if (c == '-' || (c >= '0' && c <= '9')) {
        i = number(i);
      } else {
        ++i;
      }
    }
  }

 private:
  struct Frame {
    bool object = false;
    bool expectKey = false;
    std::set<std::string> keys;
  };

  [[noreturn]] void fail(size_t offset, const std::string& what) const {
    throw core::UsageError("cannot parse " + source_ + ": " + position(text_, offset) + ": " +
                           what);
  }

  /// Skips the string starting at i; a key is checked against its object's keys.
  size_t string(size_t i) {
    const size_t start = i++;
    while (i < text_.size() && text_[i] != '"') i += text_[i] == '\\' ? 2 : 1;
    const size_t end = std::min(i + 1, text_.size());
    if (!frames_.empty() && frames_.back().object && frames_.back().expectKey) {
      frames_.back().expectKey = false;
      std::string key;
      try {
        key = nlohmann::json::parse(text_.substr(start, end - start)).get<std::string>();
      } catch (const nlohmann::json::exception&) {
        return end;  // a malformed string: the parser reports it
      }
      if (!frames_.back().keys.insert(key).second)
        fail(start, "key \"" + key + "\" given twice in one object");
    }
    return end;
  }

  size_t number(size_t i) {
    const size_t start = i;
    while (i < text_.size() && std::strchr("+-0123456789.eE", text_[i]) != nullptr) ++i;
    const std::string token = text_.substr(start, i - start);
    errno = 0;
    const double v = std::strtod(token.c_str(), nullptr);
    if (std::isinf(v))
      fail(start, "number " + token + " is outside the range of a double (about 1.8e308)");
    return i;
  }

  const std::string& text_;
  const std::string& source_;
  std::vector<Frame> frames_;
};

/// The file a write to `path` lands in: symbolic links followed.
fs::path writeTarget(const std::string& path) {
  fs::path p = path;
  std::error_code ec;
  for (int hops = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    if (hops == 40) throw core::FileError("cannot write " + path + ": too many symbolic links");
    const fs::path t = fs::read_symlink(p, ec);
    if (ec) throw core::FileError("cannot write " + path + ": " + ec.message());
    p = t.is_absolute() ? t : p.parent_path() / t;
  }
  return p;
}

const char* fileKind(fs::file_type t) {
  switch (t) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a pipe";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::regular:
      return "a file";
    default:
      return "not a regular file";
  }
}

/// The target of a write to `path`, checked to be new or a regular file in a
/// writable directory. `what` prefixes messages.
fs::path checkedTarget(const std::string& path, const std::string& what) {
  if (path.empty()) throw core::FileError(what + ": empty path");
  const fs::path target = writeTarget(path);
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  const std::string via = target.string() == path ? "" : " (the target of link " + path + ")";
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw core::FileError(what + " " + target.string() + via + ": is " + fileKind(st.type()) +
                          "; sccmix writes only regular files");
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(dir, ec))
    throw core::FileError(what + " " + target.string() + via + ": directory " + dir.string() +
                          " does not exist");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw core::FileError(what + " " + target.string() + via + ": directory " + dir.string() +
                          " is not writable");
  return target;
}

/// Writes text to a new temporary file beside target, flushed to disk; returns its path.
std::string writeTemporary(const fs::path& target, const std::string& text,
                           const std::string& path) {
  std::string tmpl = target.string() + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw core::FileError("cannot write " + path + ": " + std::strerror(errno));
  // the permissions a new file gets (0666 less the umask), or those of the file replaced
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat old {};
  const mode_t mode = ::stat(target.c_str(), &old) == 0 ? (old.st_mode & 07777) : (0666 & ~mask);
  bool ok = ::fchmod(fd, mode) == 0;
  for (size_t done = 0; ok && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<size_t>(n);
  }
  ok = ok && ::fsync(fd) == 0;
  const int err = errno;
  ok = ::close(fd) == 0 && ok;
  if (!ok) {
    ::unlink(tmpl.c_str());
    throw core::FileError("cannot write " + path + ": " + std::strerror(err ? err : EIO));
  }
  return tmpl;
}

}  // namespace

std::string readTextFile(const std::string& path, const std::string& what) {
  std::ostringstream ss;
  if (path == "-") {
    ss << std::cin.rdbuf();
    if (std::cin.bad()) throw core::FileError("cannot read " + what + " from standard input");
    return ss.str();
  }
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw core::FileError("cannot open " + what + " " + path + ": no such file");
  if (fs::is_directory(path, ec))
    throw core::FileError("cannot open " + what + " " + path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw core::FileError("cannot open " + what + " " + path + ": permission denied or unreadable");
  ss << in.rdbuf();
  if (in.bad()) throw core::FileError("cannot read " + what + " " + path);
  return ss.str();
}

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
  JsonGuard(text, source).run();
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset: turn it into line and column.
    const size_t offset = std::min(e.byte == 0 ? size_t{0} : e.byte - 1, text.size());
    std::string detail = e.what();
    if (auto pos = detail.find("syntax error"); pos != std::string::npos)
      detail = detail.substr(pos);
    throw core::UsageError("cannot parse " + source + ": " + position(text, offset) + ": " +
                           detail);
  } catch (const nlohmann::json::exception& e) {
    throw core::UsageError("cannot parse " + source + ": " + e.what());
  }
}

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
  return parseJsonText(readTextFile(path, what),
                       path == "-" ? what + " from standard input" : what + " " + path);
}

void checkOutputFile(const std::string& path, const std::string& what) {
  checkedTarget(path, what);
}

void checkOutputDirectory(const std::string& dir, const std::string& what) {
  if (dir.empty()) throw core::FileError(what + ": empty path");
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  while (!p.empty() && !fs::exists(p, ec)) {
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  if (!fs::is_directory(p, ec))
    throw core::FileError(what + " " + dir + ": " + p.string() + " is " +
                          fileKind(fs::status(p, ec).type()) + ", not a directory");
  if (::access(p.c_str(), W_OK | X_OK) != 0)
    throw core::FileError(what + " " + dir + ": directory " + p.string() + " is not writable");
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  AtomicFileSet set;
  set.stage(path, text);
  set.commit();
}

AtomicFileSet::~AtomicFileSet() {
  for (const auto& s : staged_) ::unlink(s.temporary.c_str());
}

void AtomicFileSet::stage(const std::string& path, const std::string& text) {
  const fs::path target = checkedTarget(path, "cannot write");
  staged_.push_back({target.string(), writeTemporary(target, text, path)});
}

void AtomicFileSet::commit() {
  for (size_t i = 0; i < staged_.size(); ++i) {
    if (::rename(staged_[i].temporary.c_str(), staged_[i].target.c_str()) != 0) {
      const int err = errno;
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));
      throw core::FileError("cannot write " + staged_.front().target + ": " + std::strerror(err));
    }
  }
  staged_.clear();
}

void checkStandardOutput() {
  errno = 0;
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  const int err = errno;
  if (!flushed || std::ferror(stdout) || !std::cout) {
    std::clearerr(stdout);
    std::cout.clear();
    throw core::FileError(std::string("cannot write standard output: ") +
                          std::strerror(err ? err : EIO));
  }
}

}  // namespace sccmix::app

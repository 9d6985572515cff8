#pragma once
// Reading and writing files at the application edge, with messages that
// carry context ("cannot parse recipe mix9.json: line 3, column 14: ...").
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/Errors.h"

namespace sccmix::app {

/// The deepest nesting of objects and arrays a JSON input may have. sccmix's
/// own files nest at most 4 deep; the bound keeps hostile input from
/// exhausting the stack of code that walks the document recursively.
inline constexpr int kMaxJsonDepth = 64;

/// Reads and parses a JSON file ("-" reads standard input); `what` names it
/// in messages ("recipe"). Throws core::FileError (missing, a directory,
/// unreadable) or core::UsageError (syntax, with line and column).
nlohmann::json readJsonFile(const std::string& path, const std::string& what);

/// Parses JSON text; `source` names it in messages. Beyond JSON's syntax it
/// rejects, with line and column (core::UsageError): nesting deeper than
/// kMaxJsonDepth, a key given twice in one object, and a number outside the
/// range of a double (1e400).
nlohmann::json parseJsonText(const std::string& text, const std::string& source);

/// Reads a whole file ("-": standard input; a pipe or /dev/fd/N works).
std::string readTextFile(const std::string& path, const std::string& what);

/// Writes text to a file atomically: a temporary file beside the target,
/// flushed to disk, then renamed over it, so that nothing half-written is
/// ever left. The path must be new or a regular file; a symbolic link is
/// followed and its target replaced (the link stays). A directory, a device,
/// a pipe or a socket is refused. Throws core::FileError.
void writeFileAtomically(const std::string& path, const std::string& text);

/// Checks, before any work is done, that writeFileAtomically(path) can
/// succeed: the path is new or a regular file (or a link to one) and its
/// directory exists and is writable. `what` names the option ("--csv").
void checkOutputFile(const std::string& path, const std::string& what);

/// Checks that `dir` is an existing writable directory or can be created
/// (its nearest existing ancestor is a writable directory).
void checkOutputDirectory(const std::string& dir, const std::string& what);

/// Several files written all or nothing: stage() writes each to a temporary
/// file, commit() renames them all into place; files not committed are
/// removed by the destructor.
class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();
  void stage(const std::string& path, const std::string& text);
  void commit();

 private:
  struct Staged {
    std::string target, temporary;
  };
  std::vector<Staged> staged_;
};

/// Flushes standard output and throws core::FileError if anything written to
/// it was lost (a full disk, a closed pipe).
void checkStandardOutput();

}  // namespace sccmix::app

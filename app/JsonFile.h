#pragma once
// Reading and writing JSON files at the application edge, with messages that
// carry context ("cannot parse recipe mix9.json: line 3, column 14: ...").
#include <nlohmann/json.hpp>
#include <string>

#include "core/Errors.h"

namespace sccmix::app {

/// Reads and parses a JSON file; `what` names it in messages ("recipe").
/// Throws core::FileError (missing/unreadable) or core::UsageError (syntax, with line and column).
nlohmann::json readJsonFile(const std::string& path, const std::string& what);

/// Parses JSON text; `source` names it in messages.
nlohmann::json parseJsonText(const std::string& text, const std::string& source);

/// Writes text to a file atomically (temporary file, then rename), so that
/// nothing half-written is ever left. Throws core::FileError.
void writeFileAtomically(const std::string& path, const std::string& text);

std::string readTextFile(const std::string& path, const std::string& what);

}  // namespace sccmix::app

#pragma once
// Readers for the data files into the core structs:
//   data/grades.json         -> std::vector<core::Grade>     (core/Grades.h)
//   data/classes.json        -> core::ClassRules             (core/Classes_EN206.h)
//   data/tables/*.json       -> core::CorrelationTable       (core/Correlation.h)
// and the correlation table of the project database. Every reader validates
// with the core's own checks; errors name the file and the field.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "AppContext.h"
#include "Database.h"
#include "core/Classes_EN206.h"
#include "core/Correlation.h"
#include "core/Grades.h"

namespace sccmix::app {

std::vector<core::Grade> gradesFromJson(const nlohmann::json& j, const std::string& source,
                                        const core::MaterialLibrary& materials);
core::ClassRules classRulesFromJson(const nlohmann::json& j, const std::string& source);
core::CorrelationTable correlationTableFromJson(const nlohmann::json& j, const std::string& source);

/// data/grades.json of the context (read once).
const std::vector<core::Grade>& loadGrades(const AppContext& ctx);
/// data/classes.json of the context (read once); the built-in limits if absent.
const core::ClassRules& loadClassRules(const AppContext& ctx);
core::CorrelationTable loadCorrelationTableFile(const std::string& path);

/// A correlation table of the database: by name, or the default one
/// (seeded: thesis_mix4). Throws core::FileError when there is none.
core::CorrelationTable correlationTableFromDb(const Database& db, const std::string& name = "");

}  // namespace sccmix::app

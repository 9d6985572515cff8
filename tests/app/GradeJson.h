#pragma once
// data/grades.json read by the app's own reader (app/DataFiles.h), so that the
// grade and design tests check the grades exactly as sccmix loads them.
#include <string>
#include <vector>

#include "DataFiles.h"
#include "JsonFile.h"
#include "TestMixes.h"
#include "core/Grades.h"

namespace testmix {

inline std::vector<sccmix::core::Grade> dataGrades() {
  const std::string path = std::string(SCCMIX_DATA_DIR) + "/grades.json";
  return sccmix::app::gradesFromJson(sccmix::app::readJsonFile(path, "grades"), path,
                                     thesisLibrary());
}

}  // namespace testmix

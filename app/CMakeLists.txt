# The sccmix executable: CLI11 subcommands, files, JSON, SQLite, progress.
# app_lib holds everything but main() so that tests can link it.
add_library(sccmix_app_lib STATIC
  AppContext.cpp
  JsonFile.cpp
  OptionChecks.cpp
  RecipeFile.cpp
  TextTable.cpp
  Warnings.cpp
  RecipeCommand.cpp
  ViscosityCommand.cpp
  Database.cpp
  DataFiles.cpp
  DbCommand.cpp
  ExportCommand.cpp
  MixOutput.cpp
  FlowSource.cpp
  ProportionCommand.cpp
  DesignCommand.cpp
  DesignVerify.cpp
  MixTableCommand.cpp
  SimDefaults.cpp
  SimulateCommon.cpp
  SimulateSlumpCommand.cpp
  SimulateJRingCommand.cpp
  SimulateLBoxCommand.cpp
  SimulateCommand.cpp
  SimulateResumeCommand.cpp
  Checkpoint.cpp
  Commands.cpp
  TablesCommand.cpp
  TablesFitCommand.cpp
  StrengthModelFile.cpp
  StrengthCommand.cpp
  ReportCommand.cpp
  report/Svg.cpp
  report/Html.cpp
  report/ReportMix.cpp
  report/ReportRun.cpp
)
target_include_directories(sccmix_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_definitions(sccmix_app_lib PUBLIC
  SCCMIX_VERSION="${PROJECT_VERSION}"
  SCCMIX_SOURCE_DATA_DIR="${SCCMIX_SOURCE_DATA_DIR}"
  SCCMIX_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/sccmix/data")
target_link_libraries(sccmix_app_lib
  PUBLIC sccmix::core sccmix::sim nlohmann_json::nlohmann_json CLI11::CLI11 SQLite::SQLite3 Threads::Threads
  PRIVATE sccmix::warnings)


add_executable(sccmix main.cpp)
target_link_libraries(sccmix PRIVATE sccmix_app_lib sccmix::warnings)

install(TARGETS sccmix RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION share/sccmix/data)

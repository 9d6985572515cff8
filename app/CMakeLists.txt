# The sccmix executable: CLI11 subcommands, files, JSON, SQLite, progress.
# app_lib holds everything but main() so that tests can link it.

# cpp-httplib (Debian's libcpp-httplib-dev) ships a pkg-config file, no CMake config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The web application of `sccmix serve`, compiled into the binary (serve/EmbedFiles.cmake).
set(SCCMIX_WEB_DIR ${CMAKE_CURRENT_SOURCE_DIR}/serve/web)
file(GLOB SCCMIX_WEB_FILES RELATIVE ${SCCMIX_WEB_DIR} CONFIGURE_DEPENDS
     ${SCCMIX_WEB_DIR}/*.html ${SCCMIX_WEB_DIR}/*.css ${SCCMIX_WEB_DIR}/*.js ${SCCMIX_WEB_DIR}/*.svg)
list(SORT SCCMIX_WEB_FILES)
list(TRANSFORM SCCMIX_WEB_FILES PREPEND ${SCCMIX_WEB_DIR}/ OUTPUT_VARIABLE SCCMIX_WEB_PATHS)
string(REPLACE ";" "|" SCCMIX_WEB_LIST "${SCCMIX_WEB_FILES}")
set(SCCMIX_SERVE_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/serve_assets.cpp)
add_custom_command(
  OUTPUT ${SCCMIX_SERVE_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SCCMIX_SERVE_ASSETS} -DBASE_DIR=${SCCMIX_WEB_DIR}
          "-DFILES=${SCCMIX_WEB_LIST}" -P ${CMAKE_CURRENT_SOURCE_DIR}/serve/EmbedFiles.cmake
  DEPENDS ${SCCMIX_WEB_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/serve/EmbedFiles.cmake
  COMMENT "Embedding the web application of sccmix serve"
  VERBATIM)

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
  SimulateInclusions.cpp
  SimulateSlumpCommand.cpp
  SimulateJRingCommand.cpp
  SimulateLBoxCommand.cpp
  SimulateCommand.cpp
  SimulateResumeCommand.cpp
  Checkpoint.cpp
  Commands.cpp
  TableBuild.cpp
  TableBuildJobs.cpp
  TablesCommand.cpp
  TablesFitCommand.cpp
  TablesPlanCommand.cpp
  StrengthModelFile.cpp
  StrengthCommand.cpp
  FibresCommand.cpp
  ReportCommand.cpp
  report/Svg.cpp
  report/Html.cpp
  report/ReportMix.cpp
  report/ReportRun.cpp
  ServeCommand.cpp
  serve/Security.cpp
  serve/ApiSupport.cpp
  serve/ApiRecipe.cpp
  serve/ApiDesign.cpp
  serve/ApiSimulations.cpp
  serve/ApiProject.cpp
  serve/SimulationQueue.cpp
  serve/Assets.cpp
  serve/Server.cpp
  ${SCCMIX_SERVE_ASSETS}
)
target_include_directories(sccmix_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_definitions(sccmix_app_lib PUBLIC
  SCCMIX_VERSION="${PROJECT_VERSION}"
  SCCMIX_SOURCE_DATA_DIR="${SCCMIX_SOURCE_DATA_DIR}"
  SCCMIX_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/sccmix/data")
target_link_libraries(sccmix_app_lib
  PUBLIC sccmix::core sccmix::sim nlohmann_json::nlohmann_json CLI11::CLI11 SQLite::SQLite3 Threads::Threads
         PkgConfig::CPPHTTPLIB
  PRIVATE sccmix::warnings sccmix::io_code)

add_executable(sccmix main.cpp)
target_link_libraries(sccmix PRIVATE sccmix_app_lib sccmix::warnings sccmix::io_code)

install(TARGETS sccmix RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION share/sccmix/data)

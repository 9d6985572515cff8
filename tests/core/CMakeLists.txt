add_executable(core_tests
  test_viscosity.cpp
  test_recipe.cpp
  test_paste_viscosity.cpp
  test_proportioning.cpp
  test_correlation.cpp
  test_classes.cpp
  test_grades.cpp
  test_design.cpp
)
# sccmix_app_lib only for its data-file readers (GradeJson.h): the tests check
# data/grades.json as the app loads it.
target_link_libraries(core_tests PRIVATE sccmix::core sccmix_app_lib sccmix::warnings GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(core_tests PRIVATE SCCMIX_DATA_DIR="${SCCMIX_SOURCE_DATA_DIR}")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

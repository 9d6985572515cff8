add_executable(core_tests
  test_viscosity.cpp
  test_recipe.cpp
  test_paste_viscosity.cpp
  test_proportioning.cpp
)
target_link_libraries(core_tests PRIVATE sccmix::core sccmix::warnings GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

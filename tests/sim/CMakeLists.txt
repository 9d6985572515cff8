# Verification tests of the SPH engine (coarse resolution, each well under a minute).
set(SCCMIX_SIM_TESTS
  KernelTest
  NeighbourTest
  HydrostaticTest
  DamBreakTest
  PoiseuilleTest
  SpreadTest
  TaylorGreenTest
  FluidVolumeTest
  ConnectivityTest
  EllipticalDropTest
  JRingTest
  LBoxTest
  CoarseCorrectionTest
  ViscousWarmStartTest
  DensityRelaxationTest
  TimeStepTest
  FallingFilmTest
)
foreach(t ${SCCMIX_SIM_TESTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
    list(APPEND SCCMIX_SIM_TEST_SOURCES ${t}.cpp)
  endif()
endforeach()
add_executable(sccmix_sim_tests ${SCCMIX_SIM_TEST_SOURCES})
target_link_libraries(sccmix_sim_tests PRIVATE sccmix::sim GTest::gtest_main sccmix::warnings sccmix::optimise)
include(GoogleTest)
# One OpenMP thread per test: ctest -j runs tests side by side, and the CG
# barriers of an oversubscribed solver cost more than the second thread gains.
gtest_discover_tests(sccmix_sim_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)

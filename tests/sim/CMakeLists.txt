# Verification tests of the SPH engine (coarse resolution, each well under a minute).
add_executable(sccmix_sim_tests
  KernelTest.cpp
  NeighbourTest.cpp
  HydrostaticTest.cpp
  DamBreakTest.cpp
  PoiseuilleTest.cpp
  SpreadTest.cpp
  TaylorGreenTest.cpp
  FluidVolumeTest.cpp
  ConnectivityTest.cpp
  EllipticalDropTest.cpp
  JRingTest.cpp
  LBoxTest.cpp
  CoarseCorrectionTest.cpp
  ViscousWarmStartTest.cpp
  DensityRelaxationTest.cpp
  TimeStepTest.cpp
  FallingFilmTest.cpp
)
target_link_libraries(sccmix_sim_tests PRIVATE sccmix::sim GTest::gtest_main sccmix::warnings sccmix::optimise)
include(GoogleTest)
# One OpenMP thread per test: ctest -j runs tests side by side, and the CG
# barriers of an oversubscribed solver cost more than the second thread gains.
gtest_discover_tests(sccmix_sim_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)

include(GoogleTest)
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(app)

# A table build on a one-node Slurm cluster started by the test itself (skipped, exit 77,
# where Slurm or munge is not installed or the user is not root).
add_test(NAME SlurmTableBuild
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm.sh $<TARGET_FILE:sccmix> ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmTableBuild PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
  ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

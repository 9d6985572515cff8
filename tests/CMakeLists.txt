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

# The shipped coarse engine table (data/tables/engine_coarse.json), rebuilt from scratch in a
# fresh database, equals the stored one: the engine still computes what data/tables/ holds.
add_test(NAME ShippedTables.CoarseTableRebuiltFromScratchEqualsTheStoredOne
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/build-tables.sh --check-coarse)
set_tests_properties(ShippedTables.CoarseTableRebuiltFromScratchEqualsTheStoredOne PROPERTIES
  TIMEOUT 300 ENVIRONMENT "SCCMIX=$<TARGET_FILE:sccmix>;OMP_WAIT_POLICY=PASSIVE")

# Benchmarks of the SPH engine (speed is measured here, never in tests).
add_executable(bench_slump bench_slump.cpp)
target_link_libraries(bench_slump PRIVATE sccmix::sim sccmix::warnings sccmix::optimise)
add_executable(bench_lbox bench_lbox.cpp)
target_link_libraries(bench_lbox PRIVATE sccmix::sim sccmix::warnings sccmix::optimise)
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE sccmix::sim sccmix::warnings sccmix::optimise)

# design search (core): one design < 100 ms, five grades < 1 s
add_executable(bench_design bench_design.cpp)
target_link_libraries(bench_design PRIVATE sccmix::core sccmix_app_lib benchmark::benchmark nlohmann_json::nlohmann_json)
target_include_directories(bench_design PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/core)
target_compile_definitions(bench_design PRIVATE SCCMIX_DATA_DIR="${SCCMIX_SOURCE_DATA_DIR}")

# the design commands (proportion, design, mix-table) end to end on the built sccmix (app side)
add_executable(bench_cli bench_cli.cpp)
target_link_libraries(bench_cli PRIVATE benchmark::benchmark)
target_compile_definitions(bench_cli PRIVATE SCCMIX_EXE="$<TARGET_FILE:sccmix>"
                                             SCCMIX_DATA_DIR="${SCCMIX_SOURCE_DATA_DIR}")
add_dependencies(bench_cli sccmix)

# neighbour search alone (sim): the L-box fill at the default resolution
add_executable(bench_neighbours bench_neighbours.cpp)
target_link_libraries(bench_neighbours PRIVATE sccmix::sim benchmark::benchmark sccmix::warnings sccmix::optimise)
target_include_directories(bench_neighbours PRIVATE ${PROJECT_SOURCE_DIR})

# checkpoints (sim): size per particle, time per checkpoint, overhead on the default L-box
add_executable(bench_checkpoint bench_checkpoint.cpp)
target_link_libraries(bench_checkpoint PRIVATE sccmix::sim sccmix::warnings sccmix::optimise)

# flow-time surrogates (core): a fit on 200 rows < 1 s, one prediction < 10 us
add_executable(bench_surrogate bench_surrogate.cpp)
target_link_libraries(bench_surrogate PRIVATE sccmix::core benchmark::benchmark sccmix::optimise)
target_include_directories(bench_surrogate PRIVATE ${PROJECT_SOURCE_DIR})

# the step's throughput per core (slump, L-box, periodic box; 1 and 2 threads) and the pressure
# and viscous operators' bandwidth against a STREAM triad over the same bytes
add_executable(bench_throughput bench_throughput.cpp)
target_link_libraries(bench_throughput PRIVATE sccmix::sim sccmix::warnings sccmix::optimise)

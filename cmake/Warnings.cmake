# One interface target carries the project's warning flags; every sccmix
# target links it privately. No global flags.
add_library(sccmix_warnings INTERFACE)
add_library(sccmix::warnings ALIAS sccmix_warnings)
target_compile_options(sccmix_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion-null
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual>)

# Optimisation flags that every numeric target may opt into.
add_library(sccmix_optimise INTERFACE)
add_library(sccmix::optimise ALIAS sccmix_optimise)
target_compile_options(sccmix_optimise INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<CONFIG:Release>>:-O3 -march=x86-64-v2>)

# The code of app/ and of the test programs reads options and files, sets up, writes and
# checks; the computation runs in core and sim, built with sccmix::optimise. -O1 (after the
# build type's -O3) shortens their compile time by about a third (docs/validation.md, "The
# build").
add_library(sccmix_io_code INTERFACE)
add_library(sccmix::io_code ALIAS sccmix_io_code)
add_library(sccmix::test_code ALIAS sccmix_io_code)
target_compile_options(sccmix_io_code INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<CONFIG:Release>>:-O1>)

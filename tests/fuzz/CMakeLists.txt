# libFuzzer targets for the JSON readers (docs/fuzzing.md). They build only
# the sources the readers need, instrumented with libFuzzer's coverage and
# with AddressSanitizer and UndefinedBehaviorSanitizer; the SPH engine, CLI11
# and the rest of the app stay out of the sanitizer build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SCCMIX_BUILD_FUZZERS needs clang's libFuzzer: configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
endif()

# Every instrumented object: coverage for libFuzzer, ASan, UBSan (a report
# aborts, so that libFuzzer records it as a crash), frame pointers for the
# stacks, and assertions on (nlohmann's JSON_ASSERT, the core's asserts) even
# in an optimised build.
add_library(sccmix_fuzz_flags INTERFACE)
target_compile_options(sccmix_fuzz_flags INTERFACE
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
  -fno-omit-frame-pointer -g -UNDEBUG)
target_link_options(sccmix_fuzz_flags INTERFACE -fsanitize=fuzzer,address,undefined)

# The readers and what they call: the app's JSON, recipe and data-file readers
# (DataFiles.cpp also holds the database's table reader, hence Database.cpp
# and SQLite), the material library of AppContext.cpp, and the core parts
# they validate with.
add_library(sccmix_fuzz_readers OBJECT
  ${PROJECT_SOURCE_DIR}/app/AppContext.cpp
  ${PROJECT_SOURCE_DIR}/app/Database.cpp
  ${PROJECT_SOURCE_DIR}/app/DataFiles.cpp
  ${PROJECT_SOURCE_DIR}/app/JsonFile.cpp
  ${PROJECT_SOURCE_DIR}/app/RecipeFile.cpp
  ${PROJECT_SOURCE_DIR}/core/Classes_EN206.cpp
  ${PROJECT_SOURCE_DIR}/core/Correlation.cpp
  ${PROJECT_SOURCE_DIR}/core/Errors.cpp
  ${PROJECT_SOURCE_DIR}/core/Grades.cpp
  ${PROJECT_SOURCE_DIR}/core/Materials.cpp
  ${PROJECT_SOURCE_DIR}/core/PasteViscosity.cpp
  ${PROJECT_SOURCE_DIR}/core/Recipe.cpp
  ${PROJECT_SOURCE_DIR}/core/Viscosity.cpp
  ${PROJECT_SOURCE_DIR}/core/Viscosity_GhanbariKarihaloo2009.cpp
)
target_include_directories(sccmix_fuzz_readers PUBLIC
  ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app)
target_compile_features(sccmix_fuzz_readers PUBLIC cxx_std_17)
target_link_libraries(sccmix_fuzz_readers
  PUBLIC nlohmann_json::nlohmann_json SQLite::SQLite3 sccmix_fuzz_flags
  PRIVATE sccmix::warnings)

foreach(target fuzz_recipe fuzz_table)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sccmix_fuzz_readers sccmix::warnings)
endforeach()
# The recipe reader resolves names against the source tree's material library.
target_compile_definitions(fuzz_recipe PRIVATE SCCMIX_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

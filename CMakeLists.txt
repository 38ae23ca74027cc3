cmake_minimum_required(VERSION 3.20)
project(Forehand VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# compile_commands.json: tests/structure/ compiles probes with each target's real flags.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FOREHAND_WERROR "Treat warnings as errors (CI turns this on)" OFF)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# No fused multiply-add anywhere: every operation rounds as written, so x86-64 (whose baseline and
# AVX2 builds have no FMA) and aarch64 (which has it) compute the same bits.
add_compile_options(-ffp-contract=off)
if(FOREHAND_WERROR)
  # Generated LCM code trips -Wmaybe-uninitialized at -O2 even as a SYSTEM include (PLATFORM.md).
  add_compile_options(-Werror -Wno-maybe-uninitialized)
  # GCC 12 reports impossible memcpy overlaps inside std::string operator+ at -O2 (GCC bug 105329),
  # depending on what gets inlined where; it comes and goes with unrelated edits. Keep it a warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-error=restrict)
  endif()
endif()

include(cmake/Dependencies.cmake)
include(cmake/Structure.cmake)

add_subdirectory(lcmtypes)
add_subdirectory(lib)
add_subdirectory(vehicles)
add_subdirectory(shoreside)
add_subdirectory(tools)
# What `forehand run` and `forehand launch` need and nothing else (no tests, no benchmarks):
# scripts/demo.sh builds only this, so a fresh clone reaches the demo in minutes.
add_custom_target(apps)
add_dependencies(apps forehand forehand-sim forehand-pid forehand-helm forehand-density forehand-bridge
                 forehand-shore-bridge forehand-comms forehand-collisions forehand-viewer forehand-script forehand-ais forehand-logger)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(FOREHAND_BENCH "Build the benchmarks in bench/" ON)
if(FOREHAND_BENCH)
  add_subdirectory(bench)
endif()
# Last: every target's folder checked against the rules, and its include roots given.
forehand_check_structure()

find_package(GTest REQUIRED)
include(GoogleTest)

# One binary for every unit and scenario test: one link instead of dozens on a 2-core machine.
file(GLOB_RECURSE UNIT_TESTS CONFIGURE_DEPENDS unit/*_test.cpp scenarios/*_test.cpp scenarios/support/*.cpp)
add_executable(unit_tests ${UNIT_TESTS})
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unit_tests PRIVATE forehand_tools forehand_apps forehand_runtime forehand_core forehand_web_server GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE
  FOREHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOREHAND_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Long property tests, label "long": not in the default run (scripts/test.sh excludes the label),
# run by scripts/long_tests.sh. The full 1000-encounter COLREGS stress test (the default run does
# its first 100).
add_test(NAME long.colregs_stress COMMAND unit_tests --gtest_filter=Shards/ColregsStress.*)
set_tests_properties(long.colregs_stress PROPERTIES ENVIRONMENT "FOREHAND_STRESS_ENCOUNTERS=1000" LABELS long TIMEOUT 3600)

add_subdirectory(integration)

# Real Cyclone DDS on loopback, in its own binary: only bridges and these tests link DDS.
add_executable(dds_tests dds/dds_fleet_link_test.cpp)
target_link_libraries(dds_tests PRIVATE forehand_runtime GTest::gtest_main)
forehand_uses_dds(dds_tests)
gtest_discover_tests(dds_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The build's structure rules (cmake/Structure.cmake): include probes compiled with the real
# targets' flags (compile_commands.json), and the link rules on a small CMake project.
add_test(NAME structure.rules COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cmake/structure_test.py
         --source ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR})
set_tests_properties(structure.rules PROPERTIES TIMEOUT 300)

# lib/ and every app cross-compiled and linked for aarch64 into build-aarch64/ (scripts/cross_aarch64.sh).
add_test(NAME cross.aarch64 COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/cross_aarch64.sh)
set_tests_properties(cross.aarch64 PROPERTIES LABELS "long;cross" TIMEOUT 5400 RUN_SERIAL TRUE)

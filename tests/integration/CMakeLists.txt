# Integration tests: the real executables, real LCM udpm buses (each test that uses udpm in its
# own network namespace), real log files.
foreach(script app_cli bad_input determinism both_hosts commands no_route fleet garbled comms_range isolation faults lifetime stop status_dead_apps mission_mixing readme_samples encounters colregs batch_jobs batch_resume batch_bad_input script poke ais collisions_moos)
  add_test(NAME integration.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh)
  set_tests_properties(integration.${script} PROPERTIES
    ENVIRONMENT "FOREHAND_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};FOREHAND_SRC=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600)
endforeach()
set_tests_properties(integration.both_hosts integration.commands integration.fleet integration.garbled
  integration.comms_range integration.isolation integration.faults integration.lifetime integration.stop integration.encounters
  integration.status_dead_apps integration.mission_mixing integration.poke integration.collisions_moos
  PROPERTIES RUN_SERIAL TRUE)
# The replay test renders its page in headless Chromium; it skips (77) only without chromium.
add_test(NAME integration.replay COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay.sh)
set_tests_properties(integration.replay PROPERTIES
  ENVIRONMENT "FOREHAND_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};FOREHAND_SRC=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME integration.replay_density COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_density.sh)
set_tests_properties(integration.replay_density PROPERTIES
  ENVIRONMENT "FOREHAND_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};FOREHAND_SRC=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300 SKIP_RETURN_CODE 77)
# The live viewer in headless Chromium against a launched fleet (its own network namespace).
add_test(NAME integration.viewer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer.sh)
set_tests_properties(integration.viewer PROPERTIES
  ENVIRONMENT "FOREHAND_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};FOREHAND_SRC=${PROJECT_SOURCE_DIR}"
  TIMEOUT 400 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# Recorded AIS ships in the live viewer: contacts without command buttons (headless Chromium).
add_test(NAME integration.viewer_ais COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_ais.sh)
set_tests_properties(integration.viewer_ais PROPERTIES
  ENVIRONMENT "FOREHAND_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};FOREHAND_SRC=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# A test-only tool that floods every bus of a mission with random bytes.
add_executable(forehand-garble garble.cpp)
target_link_libraries(forehand-garble PRIVATE forehand_core lcm::lcm)

# Beyond one machine (issue 17). multihost: four network namespaces joined by a bridge, one launch
# group per namespace, a link cut and restored (unshare -rn: no root needed). slurm: a one-node Slurm cluster the test starts and stops itself,
# in its own network namespace; needs root for slurmd (CI runs as root on this machine kind) and
# skips (77) without it.
add_test(NAME integration.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm.sh)
set_tests_properties(integration.slurm PROPERTIES
  ENVIRONMENT "FOREHAND_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};FOREHAND_SRC=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME integration.multihost COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/multihost.sh)
set_tests_properties(integration.multihost PROPERTIES
  ENVIRONMENT "FOREHAND_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};FOREHAND_SRC=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300 RUN_SERIAL TRUE)

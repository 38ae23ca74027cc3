# Integration tests: the real executables, real LCM udpm buses (each test that uses udpm in its
# own network namespace), real log files.
foreach(script app_cli bad_input determinism both_hosts commands no_route fleet)
  add_test(NAME integration.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh)
  set_tests_properties(integration.${script} PROPERTIES
    ENVIRONMENT "FOREHAND_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};FOREHAND_SRC=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600)
endforeach()
set_tests_properties(integration.both_hosts integration.commands integration.fleet PROPERTIES RUN_SERIAL TRUE)

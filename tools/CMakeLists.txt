# forehand_tools: run directories, log summaries, log tools (any channel, by the .lcm definitions), encounter analysis, COLREGS
# evaluation, the launcher, batch experiments and the replay, shared by the CLI and tests.
file(GLOB_RECURSE TOOL_SOURCES CONFIGURE_DEPENDS rundir/*.cpp summary/*.cpp launcher/*.cpp encounters/*.cpp colregs/*.cpp
  replay/*.cpp batch/*.cpp status/*.cpp log/*.cpp missiongen/*.cpp ais/*.cpp plot/*.cpp)
# The message definitions become C++ strings too, for the log tools' decoder (log/embed_schemas.cmake).
file(GLOB LCM_SCHEMA_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lcmtypes/*.lcm)
set(LCM_SCHEMA_CPP ${CMAKE_CURRENT_BINARY_DIR}/lcm_schema_texts.cpp)
add_custom_command(
  OUTPUT ${LCM_SCHEMA_CPP}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${LCM_SCHEMA_FILES}" -DOUT=${LCM_SCHEMA_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/log/embed_schemas.cmake
  DEPENDS ${LCM_SCHEMA_FILES} log/embed_schemas.cmake
  COMMENT "embedding the message definitions"
  VERBATIM)
set_source_files_properties(${LCM_SCHEMA_CPP} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
add_library(forehand_tools STATIC ${TOOL_SOURCES} ${LCM_SCHEMA_CPP})
target_link_libraries(forehand_tools PUBLIC forehand_apps forehand_shoreside forehand_fleet_page)

add_subdirectory(forehand)

# lcm-logger's job for forehand launch, without liblcm's receive thread (tools/logger/main.cpp).
add_executable(forehand-logger logger/main.cpp)
target_link_libraries(forehand-logger PRIVATE forehand_runtime CLI11::CLI11)

# forehand_tools: run directories, log summaries and the launcher, shared by the CLI and tests.
file(GLOB_RECURSE TOOL_SOURCES CONFIGURE_DEPENDS rundir/*.cpp summary/*.cpp launcher/*.cpp batch/*.cpp)
add_library(forehand_tools STATIC ${TOOL_SOURCES})
target_include_directories(forehand_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forehand_tools PUBLIC forehand_apps forehand_shoreside)

add_subdirectory(forehand)

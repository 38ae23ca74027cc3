# forehand_apps: every app class (linked into the in-process host) plus one executable per app.
file(GLOB_RECURSE APP_SOURCES CONFIGURE_DEPENDS *.cpp)
list(FILTER APP_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(forehand_apps STATIC ${APP_SOURCES})
target_link_libraries(forehand_apps PUBLIC forehand_runtime)

foreach(app sim pid helm density)
  add_executable(forehand-${app} ${app}/main.cpp)
  target_link_libraries(forehand-${app} PRIVATE forehand_apps)
endforeach()

# The bridge is the only vessel app that links Cyclone DDS.
add_executable(forehand-bridge bridge/main.cpp)
target_link_libraries(forehand-bridge PRIVATE forehand_apps)
forehand_uses_dds(forehand-bridge)

# forehand_shoreside: the shoreside group's app classes plus one executable per app.
# The fleet page (live viewer and replay) is its own small library: the template embedded as a
# C++ string at build time (viewer/page/embed_page.cmake), so no binary needs a file beside it.
set(FLEET_PAGE_CPP ${CMAKE_CURRENT_BINARY_DIR}/fleet_page_template.cpp)
add_custom_command(
  OUTPUT ${FLEET_PAGE_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/viewer/page/fleet_page.html -DOUT=${FLEET_PAGE_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/page/embed_page.cmake
  DEPENDS viewer/page/fleet_page.html viewer/page/embed_page.cmake
  COMMENT "embedding the fleet page")
set_source_files_properties(${FLEET_PAGE_CPP} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
add_library(forehand_fleet_page STATIC viewer/page/fleet_page.cpp viewer/page/page_colours.cpp ${FLEET_PAGE_CPP})
target_link_libraries(forehand_fleet_page PUBLIC nlohmann_json::nlohmann_json)

file(GLOB_RECURSE SHORE_SOURCES CONFIGURE_DEPENDS *.cpp)
list(FILTER SHORE_SOURCES EXCLUDE REGEX "/main\\.cpp$|/viewer/page/|/viewer/web_server\\.cpp$")
add_library(forehand_shoreside STATIC ${SHORE_SOURCES})
target_link_libraries(forehand_shoreside PUBLIC forehand_runtime forehand_fleet_page)

# The web server (Boost.Beast, header-only in Debian's libboost-dev) in a library of its own:
# only the viewer executable and the tests that serve a page need it.
add_library(forehand_web_server STATIC viewer/web_server.cpp)
target_link_libraries(forehand_web_server PUBLIC Boost::boost Threads::Threads)

add_executable(forehand-shore-bridge bridge/main.cpp)
target_link_libraries(forehand-shore-bridge PRIVATE forehand_shoreside)
forehand_uses_dds(forehand-shore-bridge)
foreach(app comms collisions script ais)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/main.cpp)
    add_executable(forehand-${app} ${app}/main.cpp)
    target_link_libraries(forehand-${app} PRIVATE forehand_shoreside)
  endif()
endforeach()
add_executable(forehand-viewer viewer/main.cpp)
target_link_libraries(forehand-viewer PRIVATE forehand_shoreside forehand_web_server)

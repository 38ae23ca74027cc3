file(GLOB CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(forehand ${CLI_SOURCES})
target_link_libraries(forehand PRIVATE forehand_tools)
# The launch's isolation check listens on the mission's DDS partition (launch_check.cpp).
forehand_uses_dds(forehand)
target_link_libraries(forehand PRIVATE forehand_web_server)  # forehand view RUN_DIR serves the replay page

# forehand_dds: the only code that touches Cyclone DDS (its headers are visible here only); linked
# through forehand_uses_dds() by the bridge executables, and by the forehand CLI for the isolation
# check of `forehand launch` (a monitor of the mission's partition).
idlc_generate(TARGET fh_dds_types FILES ${CMAKE_CURRENT_SOURCE_DIR}/envelope.idl DEFAULT_EXTENSIBILITY final)
add_library(forehand_dds STATIC dds_fleet_link.cpp)
forehand_include_root(forehand_dds dds ${PROJECT_SOURCE_DIR}/lib dds)
# The generated .c is C; link it PRIVATE into this one library (PLATFORM.md). Cyclone PRIVATE too:
# what links forehand_dds gets its FleetLink, never Cyclone's headers.
target_link_libraries(forehand_dds PRIVATE fh_dds_types CycloneDDS::ddsc PUBLIC forehand_runtime Threads::Threads)

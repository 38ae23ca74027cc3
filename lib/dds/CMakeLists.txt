# forehand_dds: the only code that touches Cyclone DDS; linked by the bridge executables, and by the
# forehand CLI for the isolation check of `forehand launch` (a monitor of the mission's partition).
idlc_generate(TARGET fh_dds_types FILES ${CMAKE_CURRENT_SOURCE_DIR}/envelope.idl DEFAULT_EXTENSIBILITY final)
add_library(forehand_dds STATIC dds_fleet_link.cpp)
target_include_directories(forehand_dds PUBLIC ${PROJECT_SOURCE_DIR}/lib)
# The generated .c is C; link it PRIVATE into this one library (PLATFORM.md).
target_link_libraries(forehand_dds PRIVATE fh_dds_types PUBLIC forehand_core CycloneDDS::ddsc Threads::Threads)

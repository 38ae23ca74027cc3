# forehand_core: math and configuration, free of any transport (no LCM, no DDS).
# Each library's areas are its include root (cmake/Structure.cmake): a new area is one word here.
set(CORE_AREAS geom marine ivp mission clock waypoint util fleet encounter comms cpa colregs density contacts stats ais)
list(TRANSFORM CORE_AREAS APPEND /*.cpp OUTPUT_VARIABLE CORE_GLOBS)
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CORE_GLOBS})
add_library(forehand_core STATIC ${CORE_SOURCES})
forehand_include_root(forehand_core core ${CMAKE_CURRENT_SOURCE_DIR} ${CORE_AREAS})
# No LCM, no DDS: its targets' builds cannot include LCM's headers (Structure.cmake).
set_target_properties(forehand_core PROPERTIES FOREHAND_TRANSPORT_FREE ON)
# The helm's per-cell loops (CPA grids and their grading, ZAIC peaks, the solver's masking) are
# selects between values computed unconditionally; GCC vectorises them only when it may ignore floating-point trap flags
# (-fno-trapping-math) and errno for sqrt (-fno-math-errno: no domain error, the argument is >= 0),
# and, at -O2, only with the cost model -O3 uses: -O2's "very-cheap" model refuses any loop whose
# length is not known to be a multiple of the vector width, i.e. every loop over a grid here.
# Values are unchanged (no reassociation, no fast-math, no FMA): nothing here reads the flags or
# errno, and a vector lane rounds as the scalar operation does.
set_source_files_properties(cpa/cpa.cpp ivp/zaic_peak.cpp ivp/objective.cpp colregs/objective.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno;-fvect-cost-model=dynamic")
# Boost::headers for Boost.Math (header-only): the t, non-central t and binomial distributions in lib/stats.
target_link_libraries(forehand_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Boost::headers)
# GeographicLib (Debian libgeographiclib-dev) for lib/ais's local frame.
target_include_directories(forehand_core SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(forehand_core PUBLIC ${GeographicLib_LIBRARIES})

# forehand_runtime: the app model and the two hosts (LCM udpm / memq), log reading and writing.
set(RUNTIME_AREAS app host log)
list(TRANSFORM RUNTIME_AREAS APPEND /*.cpp OUTPUT_VARIABLE RUNTIME_GLOBS)
file(GLOB_RECURSE RUNTIME_SOURCES CONFIGURE_DEPENDS ${RUNTIME_GLOBS})
add_library(forehand_runtime STATIC ${RUNTIME_SOURCES})
forehand_include_root(forehand_runtime runtime ${CMAKE_CURRENT_SOURCE_DIR} ${RUNTIME_AREAS})
target_link_libraries(forehand_runtime PUBLIC forehand_core fh_lcmtypes Threads::Threads)

add_subdirectory(dds)

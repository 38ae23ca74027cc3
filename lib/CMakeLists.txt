# forehand_core: math and configuration, free of any transport (no LCM, no DDS).
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS
  geom/*.cpp marine/*.cpp ivp/*.cpp mission/*.cpp clock/*.cpp waypoint/*.cpp util/*.cpp
  fleet/*.cpp encounter/*.cpp comms/*.cpp cpa/*.cpp colregs/*.cpp density/*.cpp contacts/*.cpp stats/*.cpp ais/*.cpp)
add_library(forehand_core STATIC ${CORE_SOURCES})
# The helm's per-cell loops (CPA grids and their grading, ZAIC peaks, the solver's masking) are selects between values computed
# unconditionally; GCC vectorises them only when it may ignore floating-point trap flags
# (-fno-trapping-math) and errno for sqrt (-fno-math-errno: no domain error, the argument is >= 0),
# and, at -O2, only with the cost model -O3 uses: -O2's "very-cheap" model refuses any loop whose
# length is not known to be a multiple of the vector width, i.e. every loop over a grid here.
# Values are unchanged (no reassociation, no fast-math, no FMA): nothing here reads the flags or
# errno, and a vector lane rounds as the scalar operation does.
set_source_files_properties(cpa/cpa.cpp ivp/zaic_peak.cpp ivp/objective.cpp colregs/objective.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno;-fvect-cost-model=dynamic")
target_include_directories(forehand_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Boost::headers for Boost.Math (header-only): the t, non-central t and binomial distributions in lib/stats.
target_link_libraries(forehand_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Boost::headers)
# GeographicLib (Debian libgeographiclib-dev) for lib/ais's local frame.
target_include_directories(forehand_core SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(forehand_core PUBLIC ${GeographicLib_LIBRARIES})

# forehand_runtime: the app model and the two hosts (LCM udpm / memq), log reading and writing.
file(GLOB_RECURSE RUNTIME_SOURCES CONFIGURE_DEPENDS app/*.cpp host/*.cpp log/*.cpp)
add_library(forehand_runtime STATIC ${RUNTIME_SOURCES})
target_include_directories(forehand_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(forehand_runtime PUBLIC forehand_core fh_lcmtypes Threads::Threads)

add_subdirectory(dds)

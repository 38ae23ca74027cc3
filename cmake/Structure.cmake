# The dependency rules between the top-level folders, enforced by the build (docs/ARCHITECTURE.md,
# "Enforced structure"). No target sees the repository root: each folder's headers are reachable
# only through an include root of its own in the build tree (a directory holding one symlink to the
# folder), which only that folder's targets and the targets linking them get. So
# `#include "vehicles/helm/helm_app.hpp"` from lib/ or shoreside/ finds no file, and
# forehand_check_structure() (called last by the top CMakeLists.txt) refuses to configure a link
# that breaks a rule below.

# Which folders the targets defined in each folder may use (link, and so include). A target's
# folder is the top-level folder of the CMakeLists.txt that defines it.
set(FOREHAND_MAY_USE_lcmtypes "")
set(FOREHAND_MAY_USE_lib lcmtypes lib)
set(FOREHAND_MAY_USE_vehicles lcmtypes lib vehicles)
set(FOREHAND_MAY_USE_shoreside lcmtypes lib shoreside)
set(FOREHAND_MAY_USE_tools lcmtypes lib vehicles shoreside tools)
set(FOREHAND_MAY_USE_tests lcmtypes lib vehicles shoreside tools tests)
set(FOREHAND_MAY_USE_bench lcmtypes lib vehicles shoreside tools bench)
# Folders whose targets get their own folder's include root automatically (lib/ declares its
# roots per library instead: the transport-free core must not reach the LCM runtime's headers).
set(FOREHAND_FOLDER_ROOTS vehicles shoreside tools)

# What a target with the FOREHAND_TRANSPORT_FREE property (forehand_core) may not link.
set(FOREHAND_TRANSPORT_TARGETS lcm::lcm fh_lcmtypes forehand_runtime forehand_dds CycloneDDS::ddsc)

set(FOREHAND_INCLUDE_ROOTS ${CMAKE_BINARY_DIR}/include_roots)

# forehand_include_root(<target> <root> <parent-dir> <entry>...): a directory
# include_roots/<root>/ holding a symlink <entry> -> <parent-dir>/<entry> for each entry, made
# a PUBLIC include directory of <target>. Kept in step at every configure (a removed entry goes).
function(forehand_include_root target root parent)
  _forehand_make_root(${root} ${parent} ${ARGN})
  target_include_directories(${target} PUBLIC ${FOREHAND_INCLUDE_ROOTS}/${root})
endfunction()

# _forehand_properties(<out> <target> <property>...): the values of the target's properties, as
# one list without repeats (an unset property adds nothing).
function(_forehand_properties out target)
  set(values "")
  foreach(prop ${ARGN})
    get_target_property(v ${target} ${prop})
    if(v)
      list(APPEND values ${v})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES values)
  set(${out} "${values}" PARENT_SCOPE)
endfunction()

function(_forehand_make_root root parent)
  set(dir ${FOREHAND_INCLUDE_ROOTS}/${root})
  file(MAKE_DIRECTORY ${dir})
  # Unlinks only: never a recursive removal through a symlink into the sources.
  set(wanted ${ARGN})
  file(GLOB existing LIST_DIRECTORIES true RELATIVE ${dir} ${dir}/*)
  foreach(entry ${existing})
    if(NOT entry IN_LIST wanted)
      file(REMOVE ${dir}/${entry})
    endif()
  endforeach()
  foreach(entry ${ARGN})
    if(NOT IS_DIRECTORY ${parent}/${entry})
      message(FATAL_ERROR "forehand_include_root(${root}): ${parent}/${entry} is not a directory")
    endif()
    if(IS_SYMLINK ${dir}/${entry})
      file(READ_SYMLINK ${dir}/${entry} current)
      if(current STREQUAL "${parent}/${entry}")
        continue()
      endif()
      file(REMOVE ${dir}/${entry})
    endif()
    file(CREATE_LINK ${parent}/${entry} ${dir}/${entry} SYMBOLIC)
  endforeach()
endfunction()

# forehand_uses_dds(<target>): <target> links lib/dds's wrapper (forehand_dds, a FleetLink over
# Cyclone DDS). Only the two bridges, the forehand CLI (the launch's check of the mission's DDS
# partition) and lib/dds's own tests do; Cyclone's headers stay private to lib/dds.
function(forehand_uses_dds target)
  set_property(TARGET ${target} PROPERTY FOREHAND_DDS_CLIENT ON)
  target_link_libraries(${target} PRIVATE forehand_dds)
endfunction()

# A directory of headers that stand in for a package's: each one is an #error naming the rule.
# Put first on a target's include path, it wins over the package's real header in /usr/include.
function(_forehand_poison name real_root subdir rule)
  set(dir ${FOREHAND_INCLUDE_ROOTS}/poison_${name})
  file(GLOB_RECURSE headers RELATIVE ${real_root} ${real_root}/${subdir}/*)
  if(NOT headers)
    message(FATAL_ERROR "cmake/Structure.cmake: no headers under ${real_root}/${subdir} to stand in for")
  endif()
  foreach(h ${headers})
    # Written only when missing or changed, so a reconfigure touches nothing.
    file(CONFIGURE OUTPUT ${dir}/${h} CONTENT "#error \"${rule} (docs/ARCHITECTURE.md, Enforced structure)\"\n")
  endforeach()
  set(FOREHAND_POISON_${name} ${dir} PARENT_SCOPE)
endfunction()

function(_forehand_folder_of target out)
  get_target_property(src ${target} SOURCE_DIR)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${src})
  string(REGEX REPLACE "/.*" "" folder "${rel}")
  set(${out} "${folder}" PARENT_SCOPE)
endfunction()

function(_forehand_targets_in dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    _forehand_targets_in(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# Checks every target of the project against the rules above and gives each the include
# directories it may have. Call once, after every add_subdirectory().
function(forehand_check_structure)
  get_target_property(cyclone_includes CycloneDDS::ddsc INTERFACE_INCLUDE_DIRECTORIES)
  list(GET cyclone_includes 0 cyclone_include)
  _forehand_poison(cyclone ${cyclone_include} dds
    "Cyclone DDS is visible only to lib/dds: use its FleetLink (dds/dds_fleet_link.hpp) through forehand_uses_dds()")
  _forehand_poison(lcm ${LCM_INCLUDE_DIR} lcm
    "forehand_core (lib/ math and configuration) is transport-free: LCM belongs to forehand_runtime (lib/app, lib/host, lib/log)")
  foreach(folder ${FOREHAND_FOLDER_ROOTS})
    set(root_${folder} OFF)
  endforeach()

  _forehand_targets_in(${PROJECT_SOURCE_DIR} targets)
  set(errors "")
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "UTILITY")
      continue()
    endif()
    _forehand_folder_of(${t} folder)
    if(NOT DEFINED FOREHAND_MAY_USE_${folder})
      string(APPEND errors "\n  ${t}: defined in ${folder}/, a folder with no rule in cmake/Structure.cmake")
      continue()
    endif()
    get_target_property(src ${t} SOURCE_DIR)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${src})
    set(in_lib_dds OFF)
    if(rel MATCHES "^lib/dds(/|$)")
      set(in_lib_dds ON)
    endif()

    # Links: direct ones, PRIVATE ($<LINK_ONLY:...>) included.
    _forehand_properties(links ${t} LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    list(TRANSFORM links REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1")
    list(REMOVE_DUPLICATES links)
    get_target_property(dds_client ${t} FOREHAND_DDS_CLIENT)
    get_target_property(transport_free ${t} FOREHAND_TRANSPORT_FREE)
    foreach(dep ${links})
      if(dep STREQUAL "CycloneDDS::ddsc" AND NOT in_lib_dds)
        string(APPEND errors "\n  ${t} (${rel}/) links Cyclone DDS: only lib/dds may; use its FleetLink through forehand_uses_dds()")
      endif()
      if(dep STREQUAL "forehand_dds" AND NOT dds_client)
        string(APPEND errors "\n  ${t} (${rel}/) links forehand_dds without forehand_uses_dds(): only the bridges, the forehand CLI and lib/dds's tests use DDS")
      endif()
      if(transport_free AND dep IN_LIST FOREHAND_TRANSPORT_TARGETS)
        string(APPEND errors "\n  ${t} (${rel}/) is transport-free (FOREHAND_TRANSPORT_FREE) but links ${dep}")
      endif()
      if(NOT TARGET ${dep})
        continue()
      endif()
      get_target_property(imported ${dep} IMPORTED)
      if(imported)
        continue()
      endif()
      _forehand_folder_of(${dep} dep_folder)
      if(NOT dep_folder IN_LIST FOREHAND_MAY_USE_${folder})
        list(JOIN FOREHAND_MAY_USE_${folder} ", " may)
        string(APPEND errors "\n  ${t} (${folder}/) links ${dep} (${dep_folder}/): ${folder}/ may use only ${may}")
      endif()
    endforeach()

    # Include directories: never the repository root or a folder itself, only include roots.
    _forehand_properties(dirs ${t} INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES)
    foreach(d ${dirs})
        foreach(top "" /lib /vehicles /shoreside /tools)
        if(d STREQUAL "${PROJECT_SOURCE_DIR}${top}")
          string(APPEND errors "\n  ${t}: include directory ${d} lets it include what it may not; its headers come from include roots (forehand_include_root)")
        endif()
      endforeach()
    endforeach()

    if(type STREQUAL "INTERFACE_LIBRARY")
      continue()
    endif()
    if(folder IN_LIST FOREHAND_FOLDER_ROOTS)
      if(NOT root_${folder})
        _forehand_make_root(${folder} ${PROJECT_SOURCE_DIR} ${folder})
        set(root_${folder} ON)
      endif()
      # PUBLIC for libraries: what links a vehicles/ library may include its headers.
      if(type STREQUAL "EXECUTABLE")
        target_include_directories(${t} PRIVATE ${FOREHAND_INCLUDE_ROOTS}/${folder})
      else()
        target_include_directories(${t} PUBLIC ${FOREHAND_INCLUDE_ROOTS}/${folder})
      endif()
    endif()
    if(NOT in_lib_dds)
      target_include_directories(${t} BEFORE PRIVATE ${FOREHAND_POISON_cyclone})
    endif()
    if(transport_free)
      target_include_directories(${t} BEFORE PRIVATE ${FOREHAND_POISON_lcm})
    endif()
  endforeach()
  if(errors)
    message(FATAL_ERROR "Forehand's structure rules (cmake/Structure.cmake, docs/ARCHITECTURE.md) are broken:${errors}")
  endif()
endfunction()

# Cross-compiling Forehand for aarch64 (onboard computers) with Debian's g++-aarch64-linux-gnu.
# scripts/cross_aarch64.sh fills the sysroot with Debian's arm64 packages of every dependency and
# configures build-aarch64/ with this file; build/ is never touched.
#   FOREHAND_AARCH64_SYSROOT  the unpacked arm64 packages (default: build-aarch64/sysroot)
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# An environment variable, not a cache one: try_compile re-reads this file without the cache.
if(DEFINED ENV{FOREHAND_AARCH64_SYSROOT})
  set(_fh_sysroot $ENV{FOREHAND_AARCH64_SYSROOT})
else()
  get_filename_component(_fh_sysroot ${CMAKE_CURRENT_LIST_DIR}/../build-aarch64/sysroot ABSOLUTE)
endif()
if(NOT IS_DIRECTORY ${_fh_sysroot}/usr/include)
  message(FATAL_ERROR "aarch64 toolchain: no arm64 packages in ${_fh_sysroot}; run scripts/cross_aarch64.sh")
endif()

# Headers, libraries and CMake packages from the arm64 packages only; programs (lcm-gen, idlc)
# from the host, since they run here.
set(CMAKE_FIND_ROOT_PATH ${_fh_sysroot})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# The unpacked packages are not installed, so the linker finds the libraries' own dependencies
# (glib for liblcm; OpenSSL and iceoryx for libddsc) by -rpath-link, not through ld.so.conf.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "-Wl,-rpath-link,${_fh_sysroot}/usr/lib/aarch64-linux-gnu:${_fh_sysroot}/lib/aarch64-linux-gnu")

# Debian's multiarch headers (e.g. Cyclone's dds/features.h) live in usr/include/aarch64-linux-gnu.
set(CMAKE_C_FLAGS_INIT "-isystem ${_fh_sysroot}/usr/include/aarch64-linux-gnu")
set(CMAKE_CXX_FLAGS_INIT "-isystem ${_fh_sysroot}/usr/include/aarch64-linux-gnu")

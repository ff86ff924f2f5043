# Locate the YADE build this plugin targets and copy its compile definitions and flags.
#
# YADE has no SDK: a plugin must be compiled against the source tree of exactly the release it
# loads into, with that build's definitions (they are ABI: e.g. EIGEN_DONT_ALIGN changes the
# layout of Vector3r). So we do not keep a hand-written list: we read them from the flags file
# CMake wrote when it compiled YADE's own pkg_dem library.
#
# Inputs (cache variables): YADE_SOURCE_DIR, YADE_BUILD_DIR, YADE_PREFIX.
# Outputs: target yade_abi (INTERFACE: includes, definitions, options, libyade & co),
#          YADE_VERSION, YADE_PLUGIN_DIR (where libs are loaded from), YADE_PY_DIR, YADE_EXECUTABLE.
set(YADE_SOURCE_DIR "" CACHE PATH "YADE source tree (the folder holding core/, lib/, pkg/)")
set(YADE_BUILD_DIR "" CACHE PATH "YADE build tree that compiled YADE_SOURCE_DIR")
set(YADE_PREFIX "" CACHE PATH "Install prefix of that YADE build")

foreach(var YADE_SOURCE_DIR YADE_BUILD_DIR YADE_PREFIX)
  if(NOT ${var} OR NOT IS_DIRECTORY "${${var}}")
    message(FATAL_ERROR "spheropoly: ${var} is not set to an existing folder ('${${var}}'). "
      "Run scripts/setup.sh, or pass -D${var}=... for your own YADE build "
      "(-DSPHEROPOLY_PLUGIN=OFF builds the kernel alone).")
  endif()
endforeach()

# --- the source tree's release ---
if(NOT EXISTS "${YADE_SOURCE_DIR}/RELEASE" OR NOT EXISTS "${YADE_SOURCE_DIR}/core/Scene.hpp")
  message(FATAL_ERROR "spheropoly: ${YADE_SOURCE_DIR} is not a YADE source tree (no RELEASE or core/Scene.hpp)")
endif()
file(STRINGS "${YADE_SOURCE_DIR}/RELEASE" _src_release LIMIT_COUNT 1)
string(STRIP "${_src_release}" YADE_SOURCE_VERSION)

# --- the build tree must be the one that compiled this source tree ---
set(_flags_file "${YADE_BUILD_DIR}/CMakeFiles/pkg_dem.dir/flags.make")
if(NOT EXISTS "${_flags_file}" OR NOT EXISTS "${YADE_BUILD_DIR}/CMakeCache.txt")
  message(FATAL_ERROR "spheropoly: ${YADE_BUILD_DIR} is not a configured YADE build tree (no ${_flags_file})")
endif()
file(STRINGS "${YADE_BUILD_DIR}/CMakeCache.txt" _home REGEX "^CMAKE_HOME_DIRECTORY:INTERNAL=")
string(REPLACE "CMAKE_HOME_DIRECTORY:INTERNAL=" "" _home "${_home}")
get_filename_component(_home "${_home}" REALPATH)
get_filename_component(_src_real "${YADE_SOURCE_DIR}" REALPATH)
if(NOT _home STREQUAL _src_real)
  message(FATAL_ERROR "spheropoly: the YADE build tree ${YADE_BUILD_DIR} was configured from ${_home}, "
    "not from YADE_SOURCE_DIR=${_src_real}")
endif()

# --- the installed binary's release ---
file(GLOB _configs "${YADE_PREFIX}/lib*/yade*/py/yade/config.py" "${YADE_PREFIX}/lib*/*/yade*/py/yade/config.py")
list(LENGTH _configs _nconfigs)
if(NOT _nconfigs EQUAL 1)
  message(FATAL_ERROR "spheropoly: expected exactly one installed YADE under ${YADE_PREFIX} "
    "(lib*/yade*/py/yade/config.py), found ${_nconfigs}: ${_configs}")
endif()
file(STRINGS "${_configs}" _ver REGEX "^version=")
string(REGEX REPLACE "^version='([^']*)'.*" "\\1" YADE_BINARY_VERSION "${_ver}")
if(NOT YADE_BINARY_VERSION STREQUAL YADE_SOURCE_VERSION)
  message(FATAL_ERROR "spheropoly: YADE source tree is release ${YADE_SOURCE_VERSION} but the YADE "
    "installed in ${YADE_PREFIX} is release ${YADE_BINARY_VERSION}. A plugin must be compiled against "
    "the source of the exact release it loads into.")
endif()
set(YADE_VERSION "${YADE_SOURCE_VERSION}")
get_filename_component(YADE_PY_DIR "${_configs}" DIRECTORY)        # .../py/yade
get_filename_component(YADE_PLUGIN_DIR "${YADE_PY_DIR}" DIRECTORY)  # .../py
get_filename_component(YADE_PLUGIN_DIR "${YADE_PLUGIN_DIR}" DIRECTORY)
file(STRINGS "${_configs}" _suffix REGEX "^suffix=")
string(REGEX REPLACE "^suffix='([^']*)'.*" "\\1" YADE_SUFFIX "${_suffix}")
set(YADE_EXECUTABLE "${YADE_PREFIX}/bin/yade${YADE_SUFFIX}")
if(NOT EXISTS "${YADE_EXECUTABLE}")
  message(FATAL_ERROR "spheropoly: no YADE launcher ${YADE_EXECUTABLE} in ${YADE_PREFIX}/bin")
endif()
find_library(YADE_LIBYADE NAMES yade PATHS "${YADE_PLUGIN_DIR}" NO_DEFAULT_PATH REQUIRED)
find_library(YADE_LIBPKG_COMMON NAMES pkg_common PATHS "${YADE_PLUGIN_DIR}" NO_DEFAULT_PATH REQUIRED)
find_library(YADE_LIBPKG_DEM NAMES pkg_dem PATHS "${YADE_PLUGIN_DIR}" NO_DEFAULT_PATH REQUIRED)

# --- copy definitions, includes and flags of YADE's own pkg_dem ---
file(STRINGS "${_flags_file}" _lines)
foreach(line ${_lines})
  if(line MATCHES "^CXX_DEFINES = (.*)$")
    separate_arguments(_defs UNIX_COMMAND "${CMAKE_MATCH_1}")
  elseif(line MATCHES "^CXX_INCLUDES = (.*)$")
    separate_arguments(_incs UNIX_COMMAND "${CMAKE_MATCH_1}")
  elseif(line MATCHES "^CXX_FLAGS = (.*)$")
    separate_arguments(_flags UNIX_COMMAND "${CMAKE_MATCH_1}")
  endif()
endforeach()
list(FILTER _defs EXCLUDE REGEX "_EXPORTS$")    # pkg_dem's own export macro, not ABI
list(TRANSFORM _defs REPLACE "^-D" "")
list(TRANSFORM _incs REPLACE "^-I" "")
# Output-only options that are not part of the ABI: -save-temps would drop .i/.s files next to
# every object; the standard is set by CMAKE_CXX_STANDARD below to the same gnu++17.
list(FILTER _flags EXCLUDE REGEX "^(-save-temps|-std=.*|-fPIC)$")

# A YADE built with its GUI compiles with -DYADE_OPENGL (in its flags, not its definitions).
if("-DYADE_OPENGL" IN_LIST _flags OR "YADE_OPENGL" IN_LIST _defs)
  set(YADE_OPENGL ON)
else()
  set(YADE_OPENGL OFF)
endif()

add_library(yade_abi INTERFACE)
target_compile_definitions(yade_abi INTERFACE ${_defs})
target_include_directories(yade_abi INTERFACE ${_incs})
target_compile_options(yade_abi INTERFACE ${_flags})
target_link_libraries(yade_abi INTERFACE ${YADE_LIBYADE} ${YADE_LIBPKG_COMMON} ${YADE_LIBPKG_DEM})
set(CMAKE_CXX_EXTENSIONS ON)   # YADE compiles with -std=gnu++17
message(STATUS "spheropoly: targeting YADE ${YADE_VERSION} (${YADE_PREFIX}); plugin dir ${YADE_PLUGIN_DIR}")
message(STATUS "spheropoly: YADE definitions: ${_defs}")
message(STATUS "spheropoly: YADE's GUI (the 3-D view's functors Gl1_SpheroPoly, Gl1_SpheroPolyGeom): ${YADE_OPENGL}")

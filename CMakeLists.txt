cmake_minimum_required(VERSION 3.16)
project(osgRaytrace VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(OSGRT_USE_SYSTEM_OSG
  "Build against the distribution's OpenSceneGraph instead of the patched fork (fast iteration; tests that need the fork report themselves skipped)"
  OFF)

# --- OpenSceneGraph: the patched fork (default) or the system's ------------
if(NOT OSGRT_USE_SYSTEM_OSG)
  if(NOT OSGRT_OSG_PREFIX)
    message(STATUS "Building or reusing the patched OpenSceneGraph 3.6.5 fork (tools/build-osg-fork.sh)")
    execute_process(
      COMMAND sh "${CMAKE_SOURCE_DIR}/tools/build-osg-fork.sh"
      OUTPUT_VARIABLE fork_output
      RESULT_VARIABLE fork_result)
    if(NOT fork_result EQUAL 0)
      message(FATAL_ERROR "Building the OpenSceneGraph fork failed (tools/build-osg-fork.sh exit ${fork_result})")
    endif()
    string(STRIP "${fork_output}" fork_output)
    string(REGEX REPLACE ".*\n" "" fork_prefix "${fork_output}")
  else()
    set(fork_prefix "${OSGRT_OSG_PREFIX}")
  endif()
  if(NOT EXISTS "${fork_prefix}/.osgrt-complete")
    message(FATAL_ERROR "No complete OpenSceneGraph fork at '${fork_prefix}'")
  endif()
  set(OSGRT_OSG_PREFIX "${fork_prefix}" CACHE PATH "Prefix of the patched OpenSceneGraph fork" FORCE)
  set(OSG_DIR "${OSGRT_OSG_PREFIX}")
  list(PREPEND CMAKE_PREFIX_PATH "${OSGRT_OSG_PREFIX}")
  set(OSGRT_HAVE_FORK ON)
else()
  set(OSGRT_HAVE_FORK OFF)
endif()

find_package(OpenSceneGraph 3.6.5 REQUIRED
  COMPONENTS osgDB osgGA osgUtil osgViewer osgText)
find_package(OpenThreads REQUIRED)

if(OSGRT_HAVE_FORK)
  # FindOpenSceneGraph also searches system paths; make sure it found the fork.
  string(FIND "${OSG_INCLUDE_DIR}" "${OSGRT_OSG_PREFIX}" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "FindOpenSceneGraph picked '${OSG_INCLUDE_DIR}', not the fork at '${OSGRT_OSG_PREFIX}'")
  endif()
  set(OSGRT_OSG_LIBDIR "${OSGRT_OSG_PREFIX}/lib")
  set(OSGRT_OSG_BINDIR "${OSGRT_OSG_PREFIX}/bin")
else()
  get_filename_component(OSGRT_OSG_LIBDIR "${OSG_LIBRARY}" DIRECTORY)
  set(OSGRT_OSG_BINDIR "")
endif()
set(OSGRT_OSG_PLUGINDIR "${OSGRT_OSG_LIBDIR}/osgPlugins-${OPENSCENEGRAPH_VERSION}")

# `cmake --install` puts the plugin where the fork's osgDB finds it without OSG_LIBRARY_PATH,
# and the tools beside the fork's osgviewer: built on the fork, the default install prefix is
# the fork's prefix. Against a system OSG it stays CMAKE_INSTALL_PREFIX (/usr/local) instead of
# writing into the distribution's folders. The destinations are relative to the prefix, so
# `cmake --install build --prefix STAGING` installs a complete, relocatable tree there (the
# CMake package in kit/ computes every path from its own location).
if(OSGRT_HAVE_FORK AND (CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT
                        OR CMAKE_INSTALL_PREFIX STREQUAL "/usr/local"
                        OR CMAKE_INSTALL_PREFIX STREQUAL OSGRT_FORK_INSTALL_PREFIX))
  # The last two: a build folder configured before this default, or for an older fork hash.
  set(CMAKE_INSTALL_PREFIX "${OSGRT_OSG_PREFIX}" CACHE PATH "Install prefix" FORCE)
  set(OSGRT_FORK_INSTALL_PREFIX "${OSGRT_OSG_PREFIX}" CACHE INTERNAL "")
endif()
# The library folder under the prefix: "lib" unless the caller names another. Debian's debhelper
# passes -DCMAKE_INSTALL_LIBDIR=lib/<multiarch>, where the system osgDB looks for its plugins.
if(NOT DEFINED CMAKE_INSTALL_LIBDIR)
  set(CMAKE_INSTALL_LIBDIR "lib")
endif()
set(OSGRT_INSTALL_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
set(OSGRT_INSTALL_PLUGINDIR "${OSGRT_INSTALL_LIBDIR}/osgPlugins-${OPENSCENEGRAPH_VERSION}")
set(OSGRT_INSTALL_BINDIR "bin")
message(STATUS "OpenSceneGraph ${OPENSCENEGRAPH_VERSION}: ${OSG_INCLUDE_DIR} (fork: ${OSGRT_HAVE_FORK})")

# One imported target for the whole OSG the project builds against.
add_library(osgrt_osg INTERFACE)
target_include_directories(osgrt_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(osgrt_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES} ${OPENTHREADS_LIBRARIES})
add_library(osgRaytrace::osg ALIAS osgrt_osg)

# Binaries find the OSG they were built against, in the build tree and once installed. An OSG in
# a folder the dynamic linker searches anyway (the system's) needs no RPATH: installed binaries
# then carry none, as distribution packages must not.
if(NOT OSGRT_OSG_LIBDIR IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES)
  set(CMAKE_BUILD_RPATH "${OSGRT_OSG_LIBDIR}")
  set(CMAKE_INSTALL_RPATH "${OSGRT_OSG_LIBDIR}")
endif()

# Project binaries land in one place so tests and docs can name them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

add_compile_options(-Wall -Wextra)

# Sanitizers for the project's own targets (CMakePresets.json: `asan`, `fuzz`). The OSG fork is
# a separate build and stays uninstrumented: ASan still sees the project's heap misuse and
# intercepts the fork's malloc/free, but not out-of-bounds accesses inside OSG itself.
set(OSGRT_SANITIZE "" CACHE STRING
  "Comma-separated -fsanitize= list for the project's targets, e.g. address,undefined")
if(OSGRT_SANITIZE)
  add_compile_options(-fsanitize=${OSGRT_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${OSGRT_SANITIZE})
endif()
option(OSGRT_BUILD_FUZZERS
  "Build the libFuzzer targets in fuzz/ (needs clang; see fuzz/README.md). Without it the same targets are built as corpus replayers for CTest"
  OFF)
if(OSGRT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OSGRT_BUILD_FUZZERS needs clang (libFuzzer): configure with the `fuzz` preset")
  endif()
  # Coverage instrumentation for everything the fuzz targets reach in the project's code.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

configure_file(tools/osgrt-env.sh.in "${CMAKE_BINARY_DIR}/osgrt-env.sh" @ONLY)

# The test suite (tests/, and fuzz/'s corpus replayers). A distribution package build turns it
# off (debian/rules): most tests need the OSG fork and the sample models, neither of which a
# package build has.
option(BUILD_TESTING "Build the tests in tests/ and the fuzz corpus replayers" ON)
if(BUILD_TESTING)
  enable_testing()
endif()

add_subdirectory(headless)
add_subdirectory(reference)
add_subdirectory(apps)
add_subdirectory(scenes/generator)
add_subdirectory(plugin)
add_subdirectory(kit)
if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()

# Every target's links, for the layout test (tests/layout/README.md).
include(tests/layout/TargetLinks.cmake)
osgrt_write_target_links("${CMAKE_BINARY_DIR}/target-links.tsv")

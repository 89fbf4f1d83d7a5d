cmake_minimum_required(VERSION 3.25)
# Before project(): enabling the language creates an empty CMAKE_CXX_FLAGS_<TYPE> cache entry for
# a build type given on the command line (tools/build passes -DCMAKE_BUILD_TYPE=Sanitize), and a
# cached default set after it would never apply (the Sanitize build compiled at -O0 without line
# tables until 2026-12-22). -Og compiles the instrumented code in about 60 % of the time -O1 takes
# and runs the suite as fast; -g1 (line tables) puts file:line into the reports.
set(CMAKE_CXX_FLAGS_SANITIZE "-Og -g1" CACHE STRING "C++ flags of the Sanitize build type")
mark_as_advanced(CMAKE_CXX_FLAGS_SANITIZE)
project(fovea VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FOVEA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FOVEA_BUILD_BENCHMARKS "Build fovea-bench (Google Benchmark)" ON)
option(FOVEA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (build type Sanitize by default)" OFF)

# Release unless told otherwise: the cycle budget is only meaningful with optimisation. A sanitized
# build defaults to the Sanitize build type.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  if(FOVEA_SANITIZE)
    set(CMAKE_BUILD_TYPE Sanitize CACHE STRING "Build type" FORCE)
  else()
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Build tree mirrors the install tree (bin/, lib/, lib/fovea/plugins/) so that the fovea program
# finds its plugins relative to its own location in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(FOVEA_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/fovea/plugins)
set(FOVEA_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${FOVEA_PLUGIN_INSTALL_DIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

set(FOVEA_WARNINGS -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict on `"literal" + std::string` (GCC bug 105329).
  list(APPEND FOVEA_WARNINGS -Wno-restrict)
endif()
if(FOVEA_SANITIZE)
  # Every UBSan check is fatal (-fno-sanitize-recover); tools/test --sanitize sets the run-time options.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's LeakSanitizer crashes in its exit scan ("Tracer caught signal 11", a dynamic-TLS range
  # at a bogus address) on libprotobuf's thread-local storage when the TeamCommunication plugin
  # brings the library in by dlopen, in whichever binary the layout happens to expose it. Loaded at
  # start-up its TLS is static and the scan passes, so in this build every executable and shared
  # library links it: a link option, not a link library, so that the installed SDK's targets do not
  # name protobuf in their link interface.
  find_package(Protobuf REQUIRED)
  add_link_options(LINKER:--no-as-needed ${Protobuf_LIBRARIES})
endif()
# The per-pixel and per-cell loops (the simulator's renderer, the ground projection the vision calls
# for every scanline point, the entropy map, the Evaluator's coverage grid) are Eigen arithmetic
# that -Og does not inline: in the Sanitize build the renderer took 85 % of a simulation test's
# time, 30x Release. Those files compile at -O2 there, still under both sanitizers; the rest keeps
# -Og (docs/testing.md). Call from the directory that adds the files' target.
function(fovea_optimise_when_sanitized)
  if(FOVEA_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Sanitize")
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -O2)
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(cereal REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
include(FoveaOpenCV)

include(FoveaHelpers)

add_subdirectory(framework)
add_subdirectory(framework/testing)
add_subdirectory(representations)

# Every module folder carries its own CMakeLists.txt; adding a module never touches this file.
file(GLOB_RECURSE FOVEA_MODULE_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/modules/*/CMakeLists.txt)
foreach(list_file ${FOVEA_MODULE_LISTS})
  get_filename_component(module_dir ${list_file} DIRECTORY)
  add_subdirectory(${module_dir})
endforeach()

add_subdirectory(tools)

if(FOVEA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fovea/configs)
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fovea/robots)
include(FoveaPackage)

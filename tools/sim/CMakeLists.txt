# The embedded simulator (world, renderer, platform loop) as a library for the fovea program,
# the tests and the benchmarks.
file(GLOB FOVEA_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(FOVEA_SIM_SOURCES)
  add_library(fovea_sim STATIC ${FOVEA_SIM_SOURCES})
else()
  add_library(fovea_sim INTERFACE)
endif()

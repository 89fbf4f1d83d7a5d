# The embedded simulator (world, renderer, platform loop) as a library for the fovea program,
# the tests and the benchmarks.
file(GLOB FOVEA_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fovea_sim STATIC ${FOVEA_SIM_SOURCES})
target_link_libraries(fovea_sim PUBLIC fovea::fovea fovea::representations fovea::opencv)
# Users include the simulator's headers by name ("SimulatedWorld.h").
target_include_directories(fovea_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fovea_sim PRIVATE ${FOVEA_WARNINGS})
fovea_optimise_when_sanitized(${CMAKE_CURRENT_SOURCE_DIR}/Renderer.cpp)
# The simulated GameController speaks the receiver's own packet codecs over the robot's sockets.
target_link_libraries(fovea_sim PUBLIC fovea_gamecontroller_codec fovea::net)

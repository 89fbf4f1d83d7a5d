# The robot's UDP sockets (team messages, GameController): a static library, outside the plugin
# ABI like fovea_math, linked only by the modules and tools that talk to the network.
add_library(fovea_net STATIC src/UdpSocket.cpp)
add_library(fovea::net ALIAS fovea_net)
set_target_properties(fovea_net PROPERTIES EXPORT_NAME net CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(fovea_net PRIVATE ${FOVEA_WARNINGS})
target_include_directories(fovea_net PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS fovea_net EXPORT foveaTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/fovea DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

file(GLOB FOVEA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fovea ${FOVEA_CLI_SOURCES})
# The packet codecs live with the modules that speak the protocols; `fovea inspect` reuses them.
target_link_libraries(fovea PRIVATE fovea::fovea fovea_sim fovea_teamcomm_codec fovea_gamecontroller_codec
                                    CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(fovea PRIVATE ${FOVEA_WARNINGS})
install(TARGETS fovea RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

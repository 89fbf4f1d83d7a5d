# fovea::testing: the module and pipeline harness every test folder builds on, installed with the
# SDK so that plugins built outside this tree are tested the same way. It needs no test framework.
add_library(fovea_testing STATIC src/Harness.cpp src/Program.cpp)
add_library(fovea::testing ALIAS fovea_testing)
set_target_properties(fovea_testing PROPERTIES EXPORT_NAME testing)
target_compile_options(fovea_testing PRIVATE ${FOVEA_WARNINGS})
target_include_directories(fovea_testing PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fovea_testing PUBLIC fovea::fovea)
install(TARGETS fovea_testing EXPORT foveaTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/fovea DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

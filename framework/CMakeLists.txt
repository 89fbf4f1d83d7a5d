add_subdirectory(math)
add_subdirectory(net)

# libfovea: the module system (blackboard, declarations, plugin loading, configuration, scheduler,
# logging). Its interface is what the plugin ABI version in fovea/Version.h covers.
file(GLOB FOVEA_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fovea_framework SHARED ${FOVEA_FRAMEWORK_SOURCES})
add_library(fovea::fovea ALIAS fovea_framework)
set_target_properties(fovea_framework PROPERTIES OUTPUT_NAME fovea EXPORT_NAME fovea VERSION ${PROJECT_VERSION})
target_compile_options(fovea_framework PRIVATE ${FOVEA_WARNINGS})
# Boost.DLL on std::filesystem: no Boost library to link.
target_compile_definitions(fovea_framework PUBLIC BOOST_DLL_USE_STD_FS)
target_include_directories(fovea_framework PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# fovea_math only for fovea/math/Serialization.h, which Representation.h gives every representation.
target_link_libraries(fovea_framework PUBLIC fovea_math Eigen3::Eigen yaml-cpp Boost::headers cereal::cereal ${CMAKE_DL_LIBS})
install(TARGETS fovea_framework EXPORT foveaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/fovea DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

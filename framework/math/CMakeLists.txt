# Geometry, Gaussians, grids, camera projection: a static library each user links into itself, so
# that a change here (inlining a function, a new member) never touches the plugin ABI; see
# fovea/Version.h. It knows nothing of the framework: its include root holds only fovea/math/.
file(GLOB FOVEA_MATH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fovea_math STATIC ${FOVEA_MATH_SOURCES})
add_library(fovea::math ALIAS fovea_math)
fovea_optimise_when_sanitized(${CMAKE_CURRENT_SOURCE_DIR}/src/CameraModel.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/GroundProjection.cpp)
# Each plugin keeps its copy to itself instead of exporting it to the plugins loaded after it.
set_target_properties(fovea_math PROPERTIES EXPORT_NAME math CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(fovea_math PRIVATE ${FOVEA_WARNINGS})
target_include_directories(fovea_math PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fovea_math PUBLIC Eigen3::Eigen cereal::cereal)
install(TARGETS fovea_math EXPORT foveaTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/fovea DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

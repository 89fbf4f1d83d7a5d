# SelfLocator and BallLocator in closed loop on the simulator (rendered images, real vision).
fovea_add_test(localization_tests SOURCES SelfLocatorTest.cpp BallLocatorTest.cpp LIBS fovea_sim fovea::testing)
add_dependencies(localization_tests CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor VisionDebugImageProvider SelfLocator BallLocator)

# Tracking, kidnap recovery and global localization with maturing on and off:
# build/bin/fovea-localization-report.
add_executable(fovea-localization-report LocalizationReport.cpp)
target_link_libraries(fovea-localization-report PRIVATE fovea::fovea fovea::testing fovea_sim)
target_compile_options(fovea-localization-report PRIVATE ${FOVEA_WARNINGS})
add_dependencies(fovea-localization-report CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor VisionDebugImageProvider SelfLocator)

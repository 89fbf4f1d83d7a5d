# Ground projection with uncertainty, colour classes, and the perception modules on rendered images.
fovea_add_test(perception_tests
  SOURCES GroundProjectionTest.cpp CameraMatrixProviderTest.cpp ColorTableProviderTest.cpp ColorScanlineProviderTest.cpp
          ObstaclePerceptorTest.cpp BallPerceptorTest.cpp LandmarkPerceptorTest.cpp VisionDebugImageProviderTest.cpp
          FieldBoundaryProviderTest.cpp LinePerceptorTest.cpp ColorAdaptationTest.cpp FootBelowImageTest.cpp
          ${PROJECT_SOURCE_DIR}/modules/perception/ColorTableProvider/ColorClassifier.cpp
  LIBS fovea_sim fovea::testing)
target_include_directories(perception_tests PRIVATE ${PROJECT_SOURCE_DIR}/modules/perception/ColorTableProvider)
set(FOVEA_VISION_CHAIN CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor LinePerceptor
    VisionDebugImageProvider)
add_dependencies(perception_tests ${FOVEA_VISION_CHAIN} VisionObstacleMapper ObstacleMapFusion)

# Detection figures on a rendered test set: build/bin/fovea-vision-report [--json].
add_executable(fovea-vision-report PerceptionReport.cpp)
target_link_libraries(fovea-vision-report PRIVATE fovea::fovea fovea_sim)
target_compile_options(fovea-vision-report PRIVATE ${FOVEA_WARNINGS})
add_dependencies(fovea-vision-report ${FOVEA_VISION_CHAIN})

# `fovea perceive` on rendered PNGs, through the program.
fovea_add_test(perceive_tests SOURCES PerceiveCommandTest.cpp LIBS fovea_sim fovea::testing nlohmann_json::nlohmann_json)
add_dependencies(perceive_tests fovea ${FOVEA_VISION_CHAIN})
target_compile_definitions(perceive_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>" FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

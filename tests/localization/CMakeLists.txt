# SelfLocator and BallLocator in closed loop on the simulator (rendered images, real vision).
fovea_add_test(localization_tests SOURCES SelfLocatorTest.cpp BallLocatorTest.cpp LIBS fovea_sim fovea::testing)
add_dependencies(localization_tests CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor LinePerceptor VisionDebugImageProvider SelfLocator BallLocator)

# Tracking, kidnap recovery and global localization with maturing on and off:
# build/bin/fovea-localization-report.
add_executable(fovea-localization-report LocalizationReport.cpp)
target_link_libraries(fovea-localization-report PRIVATE fovea::fovea fovea::testing fovea_sim)
target_compile_options(fovea-localization-report PRIVATE ${FOVEA_WARNINGS})
add_dependencies(fovea-localization-report CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor LinePerceptor VisionDebugImageProvider SelfLocator)

# Line-based localization: the SelfLocator's field model, line sensor model and candidate pool
# compiled in, and the module on synthetic LinePercepts.
set(self_locator_dir ${PROJECT_SOURCE_DIR}/modules/modeling/SelfLocator)
fovea_add_test(line_localization_tests SOURCES LineLocalizationTest.cpp
               ${self_locator_dir}/SensorModel.cpp ${self_locator_dir}/CandidatePool.cpp LIBS fovea_sim fovea::testing)
target_include_directories(line_localization_tests PRIVATE ${self_locator_dir})
add_dependencies(line_localization_tests SelfLocator)

# Line-based localization on the 2024 field, maturing on and off, resets against the ground truth:
# build/bin/fovea-line-localization-report.
add_executable(fovea-line-localization-report LineLocalizationReport.cpp)
target_link_libraries(fovea-line-localization-report PRIVATE fovea::fovea fovea::testing fovea_sim)
target_compile_options(fovea-line-localization-report PRIVATE ${FOVEA_WARNINGS})
add_dependencies(fovea-line-localization-report CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor LinePerceptor VisionDebugImageProvider SelfLocator)

# The symmetry resolved by the team: three robots with team communication on the 2024 field, one
# kidnapped onto its mirrored pose, with the teammates' ball check on and off (fovea run's
# simulation loop linked in): build/bin/fovea-mirror-report.
add_executable(fovea-mirror-report MirrorReport.cpp ${PROJECT_SOURCE_DIR}/tools/fovea/SimulationRun.cpp)
target_link_libraries(fovea-mirror-report PRIVATE fovea::fovea fovea::testing fovea_sim)
target_include_directories(fovea-mirror-report PRIVATE ${PROJECT_SOURCE_DIR}/tools/fovea)
target_compile_options(fovea-mirror-report PRIVATE ${FOVEA_WARNINGS})
add_dependencies(fovea-mirror-report CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider
                 ObstaclePerceptor BallPerceptor LandmarkPerceptor LinePerceptor VisionDebugImageProvider SelfLocator
                 BallLocator TeamCommunication TrajectoryWalker)

# The same kidnap end to end as a test: 8 s per case in Release, labelled long because the
# sanitized build would run three full vision pipelines on rendered images.
fovea_add_test(mirror_pipeline_tests SOURCES MirrorPipelineTest.cpp ${PROJECT_SOURCE_DIR}/tools/fovea/SimulationRun.cpp
               LIBS fovea_sim fovea::testing LABELS long)
target_include_directories(mirror_pipeline_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/fovea)
add_dependencies(mirror_pipeline_tests CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider
                 ObstaclePerceptor BallPerceptor LandmarkPerceptor LinePerceptor VisionDebugImageProvider SelfLocator
                 BallLocator TeamCommunication TrajectoryWalker)

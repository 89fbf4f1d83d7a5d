# The Evaluator's metric definitions on hand-made ground truth, the sector baseline, and a short
# obstacle-accuracy experiment and a one-seed gaze-coverage (Table II) run through the fovea program.
fovea_add_test(evaluation_tests SOURCES EvaluatorTest.cpp SectorObstacleModelTest.cpp ExperimentTest.cpp
               LIBS fovea_sim nlohmann_json::nlohmann_json)
add_dependencies(evaluation_tests Evaluator SectorObstacleModel fovea CameraMatrixProvider ColorTableProvider ColorScanlineProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor VisionDebugImageProvider SelfLocator
                 VisionObstacleMapper StaticObstacleMapper ObstacleMapFusion BallLocator EntropyMapProvider
                 ActiveGazeControl HeadMotionController LookAtBall ScanPattern RoleProvider TrajectoryWalker
                 TeamCommunication TeammateObstacleMapper)
target_compile_definitions(evaluation_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")

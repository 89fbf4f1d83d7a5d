# The Evaluator's metric definitions on hand-made ground truth, the sector baseline, and a short
# obstacle-accuracy experiment (two jobs against one), a one-seed gaze-coverage (Table II) run, the
# experiment file errors and `experiment list` through the fovea program.
fovea_add_test(evaluation_tests SOURCES EvaluatorTest.cpp SectorObstacleModelTest.cpp ExperimentTest.cpp
               LIBS fovea_sim nlohmann_json::nlohmann_json)
add_dependencies(evaluation_tests Evaluator SectorObstacleModel fovea CameraMatrixProvider ColorTableProvider ColorScanlineProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor VisionDebugImageProvider SelfLocator
                 VisionObstacleMapper StaticObstacleMapper ObstacleMapFusion BallLocator EntropyMapProvider
                 ActiveGazeControl HeadMotionController LookAtBall ScanPattern RoleProvider TrajectoryWalker
                 TeamCommunication TeammateObstacleMapper FixedHead WalkInPlace GroundTruthPose)
target_compile_definitions(evaluation_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")

# An installed fovea finds its experiment files in share/fovea/configs beside it, from any working
# directory (the prefix is the SDK test's, tests/sdkcheck).
add_test(NAME installed_experiment_list COMMAND ${CMAKE_BINARY_DIR}/sdk-prefix/bin/fovea experiment list
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(installed_experiment_list PROPERTIES FIXTURES_REQUIRED sdk_installed LABELS sdk
                     PASS_REGULAR_EXPRESSION "gaze-coverage .*ghosts .*obstacle-accuracy .*timing ")

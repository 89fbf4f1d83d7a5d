# The Evaluator's metric definitions on hand-made ground truth, the sector baseline, and a short
# obstacle-accuracy experiment (two jobs against one), a one-seed gaze-coverage (Table II) run, the
# experiment file errors and `experiment list` through the fovea program.
fovea_add_test(evaluation_tests SOURCES EvaluatorTest.cpp SectorObstacleModelTest.cpp ExperimentTest.cpp
               LIBS fovea_sim nlohmann_json::nlohmann_json)
add_dependencies(evaluation_tests Evaluator SectorObstacleModel fovea CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor LinePerceptor VisionDebugImageProvider SelfLocator
                 VisionObstacleMapper StaticObstacleMapper ObstacleMapFusion BallLocator EntropyMapProvider
                 ActiveGazeControl HeadMotionController LookAtBall ScanPattern RoleProvider TrajectoryWalker
                 TeamCommunication TeammateObstacleMapper FixedHead WalkInPlace GroundTruthPose
                 PathPlanner PathFollower Striker GroundTruthObstacleMapper SectorObstacleMapper)
target_compile_definitions(evaluation_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")

# An installed fovea finds its experiment files in share/fovea/configs beside it, from any working
# directory (the prefix is the SDK test's, tests/sdkcheck).
add_test(NAME installed_experiment_list COMMAND ${CMAKE_BINARY_DIR}/sdk-prefix/bin/fovea experiment list
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(installed_experiment_list PROPERTIES FIXTURES_REQUIRED sdk_installed LABELS sdk
                     PASS_REGULAR_EXPRESSION "gaze-coverage .*ghosts .*obstacle-accuracy .*timing ")

# The recall outside the own view (modules/evaluation/Evaluator/UnseenRecall.cpp), compiled in.
fovea_add_test(unseen_recall_tests SOURCES UnseenRecallTest.cpp ${PROJECT_SOURCE_DIR}/modules/evaluation/Evaluator/UnseenRecall.cpp
               LIBS fovea::representations)
target_include_directories(unseen_recall_tests PRIVATE ${PROJECT_SOURCE_DIR}/modules/evaluation/Evaluator)

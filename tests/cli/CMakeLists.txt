# The terminal report of `fovea run` and `fovea experiment` (metrics table, progress line) and the
# index page of `--snapshots`, as functions and through the program's real output.
fovea_add_test(cli_report_tests SOURCES RunReportTest.cpp ProgressTest.cpp SnapshotIndexTest.cpp ReportOutputTest.cpp
               LIBS fovea_report fovea_figures fovea::testing nlohmann_json::nlohmann_json)
add_dependencies(cli_report_tests fovea CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider BallPerceptor
                 GroundTruthPose BallLocator LookAtBall HeadMotionController Evaluator)
target_compile_definitions(cli_report_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>" FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

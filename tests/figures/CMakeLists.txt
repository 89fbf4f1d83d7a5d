# The figure library on hand-made maps and cameras, and `fovea run --snapshots` end to end.
fovea_add_test(figure_tests SOURCES FiguresTest.cpp RunSnapshotsTest.cpp LIBS fovea_figures fovea_sim fovea::testing)
add_dependencies(figure_tests fovea CameraMatrixProvider ColorTableProvider ColorScanlineProvider FieldBoundaryProvider ObstaclePerceptor BallPerceptor LandmarkPerceptor LinePerceptor VisionDebugImageProvider SelfLocator BallLocator VisionObstacleMapper
                 StaticObstacleMapper ObstacleMapFusion)
target_compile_definitions(figure_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")
# The roles-over-time plot of match.csv (docs/match.md), on hand-written timelines.
fovea_add_test(match_figure_tests SOURCES MatchFigureTest.cpp LIBS fovea_figures)

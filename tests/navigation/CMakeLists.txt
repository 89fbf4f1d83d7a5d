# Path planning and following on the fused obstacle map, driven through the module harness, and
# the striker pipeline on the simulator (which links the fovea program's simulation loop).
fovea_add_test(navigation_tests SOURCES PathPlannerTest.cpp PathFollowerTest.cpp StrikerTest.cpp ObstacleTrackerTest.cpp
               ${PROJECT_SOURCE_DIR}/tools/fovea/SimulationRun.cpp LIBS fovea_sim fovea::testing)
target_include_directories(navigation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/fovea)
target_compile_definitions(navigation_tests PRIVATE FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(navigation_tests PathPlanner PathFollower Striker ObstacleTracker)

# The Evaluator's navigation metrics (compiled in) on hand-built ground truth, and the map sources
# of the navigation experiment (GroundTruthObstacleMapper, SectorObstacleMapper).
fovea_add_test(navigation_metrics_tests SOURCES NavigationMetricsTest.cpp
               ${PROJECT_SOURCE_DIR}/modules/evaluation/Evaluator/Navigation.cpp
               LIBS fovea::representations fovea::testing)
target_include_directories(navigation_metrics_tests PRIVATE ${PROJECT_SOURCE_DIR}/modules/evaluation/Evaluator)
add_dependencies(navigation_metrics_tests GroundTruthObstacleMapper SectorObstacleMapper)

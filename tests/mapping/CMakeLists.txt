# Grid math, the occupancy representation, and the mapping modules driven through real pipelines.
# NO_LEAK_CHECK: LeakSanitizer's exit scan crashes in this binary as in navigation_metrics_tests
# (tests/navigation/CMakeLists.txt: "Tracer caught signal 11" on a dynamic-TLS entry left by an
# unloaded plugin), after every test has passed; it began with the layout of 2026-12-22's build.
fovea_add_test(mapping_tests SOURCES GridTest.cpp OccupancyLayerTest.cpp MappingModulesTest.cpp LIBS fovea::testing
               NO_LEAK_CHECK)
add_dependencies(mapping_tests VisionObstacleMapper StaticObstacleMapper TeammateObstacleMapper ObstacleMapFusion)
# The shared obstacle layer (teammates' reported obstacles), alone and in the fusion.
fovea_add_test(shared_mapping_tests SOURCES SharedObstacleMapperTest.cpp LIBS fovea::testing)
add_dependencies(shared_mapping_tests SharedObstacleMapper VisionObstacleMapper TeammateObstacleMapper ObstacleMapFusion)

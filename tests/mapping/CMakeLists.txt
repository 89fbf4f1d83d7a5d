# Grid math, the occupancy representation, and the mapping modules driven through real pipelines.
fovea_add_test(mapping_tests SOURCES GridTest.cpp OccupancyLayerTest.cpp MappingModulesTest.cpp LIBS fovea::testing)
add_dependencies(mapping_tests VisionObstacleMapper StaticObstacleMapper TeammateObstacleMapper ObstacleMapFusion)

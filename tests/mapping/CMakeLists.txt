# Grid math, the occupancy representation, and the mapping modules driven through real pipelines.
fovea_add_test(mapping_tests SOURCES GridTest.cpp OccupancyLayerTest.cpp MappingModulesTest.cpp LIBS fovea::testing)
add_dependencies(mapping_tests VisionObstacleMapper StaticObstacleMapper TeammateObstacleMapper ObstacleMapFusion)
# The shared obstacle layer (teammates' reported obstacles), alone and in the fusion.
fovea_add_test(shared_mapping_tests SOURCES SharedObstacleMapperTest.cpp LIBS fovea::testing)
add_dependencies(shared_mapping_tests SharedObstacleMapper VisionObstacleMapper TeammateObstacleMapper ObstacleMapFusion)

fovea_add_module(ObstaclePerceptor SOURCES ObstaclePerceptor.cpp LIBS fovea::opencv)

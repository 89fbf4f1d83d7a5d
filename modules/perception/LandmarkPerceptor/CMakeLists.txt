fovea_add_module(LandmarkPerceptor SOURCES LandmarkPerceptor.cpp LIBS fovea::opencv)

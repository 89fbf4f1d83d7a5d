fovea_add_module(BallPerceptor SOURCES BallPerceptor.cpp LIBS fovea::opencv)

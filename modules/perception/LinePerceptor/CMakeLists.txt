fovea_add_module(LinePerceptor SOURCES LinePerceptor.cpp LIBS fovea::opencv)

fovea_add_module(BallLocator SOURCES BallLocator.cpp)

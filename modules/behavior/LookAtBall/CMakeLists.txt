fovea_add_module(LookAtBall SOURCES LookAtBall.cpp)

fovea_add_module(Striker SOURCES Striker.cpp)

fovea_add_module(WalkInPlace SOURCES WalkInPlace.cpp)

fovea_add_module(FixedHead SOURCES FixedHead.cpp)

fovea_add_module(PathFollower SOURCES PathFollower.cpp)

fovea_add_module(PathPlanner SOURCES PathPlanner.cpp)

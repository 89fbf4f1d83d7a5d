fovea_add_module(RoleProvider SOURCES RoleProvider.cpp)

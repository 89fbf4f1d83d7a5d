fovea_add_module(SelfLocator SOURCES SelfLocator.cpp)

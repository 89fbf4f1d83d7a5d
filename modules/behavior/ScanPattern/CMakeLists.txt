fovea_add_module(ScanPattern SOURCES ScanPattern.cpp)

fovea_add_module(ScanlineVision SOURCES ScanlineVision.cpp ColorClassifier.cpp LIBS fovea::opencv)

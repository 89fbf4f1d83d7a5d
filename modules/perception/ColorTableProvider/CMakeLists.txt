fovea_add_module(ColorTableProvider SOURCES ColorTableProvider.cpp ColorClassifier.cpp LIBS fovea::opencv)

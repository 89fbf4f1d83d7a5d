fovea_add_module(FieldBoundaryProvider SOURCES FieldBoundaryProvider.cpp LIBS fovea::opencv)

fovea_add_module(ColorScanlineProvider SOURCES ColorScanlineProvider.cpp LIBS fovea::opencv)

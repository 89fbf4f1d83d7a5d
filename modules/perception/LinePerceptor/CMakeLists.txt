fovea_add_module(LinePerceptor SOURCES LinePerceptor.cpp LIBS fovea::opencv)
# Per-pixel or per-cell loops: at -Og they took 6 ms a cycle in the Sanitize build (docs/testing.md).
fovea_optimise_when_sanitized(LinePerceptor.cpp)

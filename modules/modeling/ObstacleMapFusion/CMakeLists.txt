fovea_add_module(ObstacleMapFusion SOURCES ObstacleMapFusion.cpp)
# Per-pixel or per-cell loops: at -Og they took 6 ms a cycle in the Sanitize build (docs/testing.md).
fovea_optimise_when_sanitized(ObstacleMapFusion.cpp)

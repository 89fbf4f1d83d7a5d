fovea_add_module(MatchBehavior SOURCES MatchBehavior.cpp)

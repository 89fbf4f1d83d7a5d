fovea_add_module(Evaluator SOURCES Evaluator.cpp GhostMetric.cpp UnseenRecall.cpp MapQuality.cpp Navigation.cpp)
fovea_optimise_when_sanitized(Evaluator.cpp)

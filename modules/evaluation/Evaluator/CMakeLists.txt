fovea_add_module(Evaluator SOURCES Evaluator.cpp)

fovea_add_module(SelfLocator SOURCES SelfLocator.cpp SensorModel.cpp CandidatePool.cpp ClusterEstimate.cpp)
# The per-particle line, intersection and landmark matches are small-matrix Eigen arithmetic that
# -Og does not inline: in the Sanitize build SelfLocator took 114 ms per cycle, about 440 times its
# Release time, and most of the sanitized suite's time.
fovea_optimise_when_sanitized(SelfLocator.cpp SensorModel.cpp CandidatePool.cpp ClusterEstimate.cpp)

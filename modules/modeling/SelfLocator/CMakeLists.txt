fovea_add_module(SelfLocator SOURCES SelfLocator.cpp SensorModel.cpp CandidatePool.cpp ClusterEstimate.cpp FieldModel.cpp)

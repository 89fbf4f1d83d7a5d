# The field's static line features (representations/platform/FieldFeatures.h) derived from the
# field files: what SelfLocator and EntropyMapProvider both build on.
fovea_add_test(field_features_tests SOURCES FieldFeaturesTest.cpp LIBS fovea_sim)

# Path planning on the fused obstacle map, driven through the module harness.
fovea_add_test(navigation_tests SOURCES PathPlannerTest.cpp PathFollowerTest.cpp LIBS fovea::testing)
add_dependencies(navigation_tests PathPlanner PathFollower)

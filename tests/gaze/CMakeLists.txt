# The gaze modules (entropy map, candidates, FOVE, head control, baselines, role) driven through
# real pipelines, and the head's inverse kinematics against the simulator's camera chain.
fovea_add_test(gaze_tests SOURCES GazeTest.cpp LIBS fovea_sim fovea::testing)
add_dependencies(gaze_tests EntropyMapProvider ActiveGazeControl HeadMotionController LookAtBall ScanPattern RoleProvider
                 TrajectoryWalker)

# The match on the simulator: the GameController broadcast over loopback UDP, the robots' states
# and behaviour following it, kicks and goals (links the fovea program's simulation loop).
fovea_add_test(match_tests SOURCES MatchTest.cpp MatchBehaviorTest.cpp ${PROJECT_SOURCE_DIR}/tools/fovea/SimulationRun.cpp
               LIBS fovea_sim fovea::testing)
target_include_directories(match_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/fovea)
target_compile_definitions(match_tests PRIVATE FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")
add_dependencies(match_tests fovea MatchBehavior GameControllerReceiver RoleProvider TeamCommunication PathPlanner
                 PathFollower)

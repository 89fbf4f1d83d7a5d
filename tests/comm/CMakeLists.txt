fovea_add_test(comm_codec_test SOURCES GameControllerPacketTest.cpp TeamMessageTest.cpp
               LIBS fovea_teamcomm_codec fovea_gamecontroller_codec nlohmann_json::nlohmann_json)
# Drives the module plugins through real pipelines over loopback UDP.
fovea_add_test(comm_modules_test SOURCES CommModulesTest.cpp LIBS fovea_teamcomm_codec fovea_gamecontroller_codec fovea::testing)
add_dependencies(comm_modules_test TeamCommunication GameControllerReceiver TeammateObstacleMapper SharedObstacleMapper
                 ObstacleMapFusion)

# `fovea inspect` as a user runs it, on packets written byte by byte.
fovea_add_test(inspect_cli_tests SOURCES InspectCliTest.cpp LIBS fovea_teamcomm_codec nlohmann_json::nlohmann_json fovea::testing)
add_dependencies(inspect_cli_tests fovea)
target_compile_definitions(inspect_cli_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")

# RoleProvider's team roles: the negotiation on its own and two robots agreeing over loopback UDP.
fovea_add_test(role_tests SOURCES RoleNegotiationTest.cpp ${PROJECT_SOURCE_DIR}/tools/fovea/SimulationRun.cpp
               LIBS fovea_sim fovea::testing)
target_include_directories(role_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/fovea)
target_compile_definitions(role_tests PRIVATE FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(role_tests RoleProvider TeamCommunication PathPlanner PathFollower Striker)

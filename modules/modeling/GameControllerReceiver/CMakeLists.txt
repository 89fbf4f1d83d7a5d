# Pure packet codecs, shared by the module, the fovea inspect command, the tests and the fuzzers.
add_library(fovea_gamecontroller_codec STATIC GameControllerPacket.cpp GameControllerPacketV12.cpp
            GameControllerReturnPacket.cpp GameControllerStateUpdate.cpp)
target_include_directories(fovea_gamecontroller_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fovea_gamecontroller_codec PUBLIC fovea::representations PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(fovea_gamecontroller_codec PRIVATE ${FOVEA_WARNINGS})
set_target_properties(fovea_gamecontroller_codec PROPERTIES POSITION_INDEPENDENT_CODE ON)

fovea_add_module(GameControllerReceiver SOURCES GameControllerReceiver.cpp LIBS fovea_gamecontroller_codec fovea::net)

fovea_add_test(comm_codec_test SOURCES GameControllerPacketTest.cpp TeamMessageTest.cpp
               LIBS fovea_teamcomm_codec fovea_gamecontroller_codec nlohmann_json::nlohmann_json)

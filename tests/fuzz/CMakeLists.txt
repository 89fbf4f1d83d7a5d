# libFuzzer targets for the packet parsers. They need clang (libFuzzer and its coverage
# instrumentation), which need not be the project's compiler, so each target is one clang++
# invocation over the fuzzer and the codec sources instead of a CMake target.
find_program(FOVEA_CLANGXX NAMES clang++ clang++-14)
if(NOT FOVEA_CLANGXX)
  message(STATUS "clang++ not found: libFuzzer targets are not built")
  return()
endif()
find_package(Protobuf REQUIRED)

set(gc_dir ${PROJECT_SOURCE_DIR}/modules/modeling/GameControllerReceiver)
set(team_dir ${PROJECT_SOURCE_DIR}/modules/modeling/TeamCommunication)
get_target_property(team_proto_sources fovea_teamcomm_codec FOVEA_PROTO_SOURCES)
get_filename_component(team_generated_dir "${team_proto_sources}" DIRECTORY)
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
# The GameController fuzzer decodes into GameState, a header-only representation (cereal, Eigen).
get_target_property(cereal_include cereal::cereal INTERFACE_INCLUDE_DIRECTORIES)
set(representations_root ${PROJECT_BINARY_DIR}/representations/include)
set(framework_include ${PROJECT_SOURCE_DIR}/framework/include)
set(math_include ${PROJECT_SOURCE_DIR}/framework/math/include)
set(fuzz_flags -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

# fovea_add_fuzzer(<name> SOURCES <src>... INCLUDES <dir>... [LIBS <flag>...] [DEPENDS <target>...])
function(fovea_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDES;LIBS;DEPENDS" ${ARGN})
  set(binary ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${name})
  list(TRANSFORM ARG_INCLUDES PREPEND -I)
  add_custom_command(OUTPUT ${binary}
                     COMMAND ${FOVEA_CLANGXX} ${fuzz_flags} ${ARG_INCLUDES} ${ARG_SOURCES} -o ${binary} ${ARG_LIBS}
                     DEPENDS ${ARG_SOURCES} ${ARG_DEPENDS}
                     COMMENT "Building libFuzzer target ${name}" VERBATIM)
  add_custom_target(${name}_build ALL DEPENDS ${binary})
  # New inputs go to the first (build-tree) corpus directory; the checked-in seeds stay untouched.
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${corpus})
  add_test(NAME ${name} COMMAND ${binary} -max_total_time=20 -max_len=1024 -rss_limit_mb=1024 ${corpus}
                                ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

fovea_add_fuzzer(GameControllerPacketFuzzer
                 SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/GameControllerPacketFuzzer.cpp ${gc_dir}/GameControllerPacket.cpp
                         ${gc_dir}/GameControllerPacketV12.cpp ${gc_dir}/GameControllerReturnPacket.cpp
                         ${gc_dir}/GameControllerStateUpdate.cpp
                 INCLUDES ${gc_dir} ${representations_root} ${framework_include} ${math_include} ${eigen_include}
                          ${cereal_include})
fovea_add_fuzzer(TeamMessageFuzzer
                 SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/TeamMessageFuzzer.cpp ${team_dir}/TeamMessage.cpp ${team_proto_sources}
                 INCLUDES ${team_dir} ${team_generated_dir} ${eigen_include}
                 LIBS ${Protobuf_LIBRARIES} -pthread
                 DEPENDS fovea_teamcomm_codec)

include(GoogleTest)
find_package(GTest REQUIRED)
# fovea_add_test(<name> SOURCES <src>... [LIBS <lib>...] [LABELS <label>...])
# A test sees the framework, fovea_math and the representations; module folders, the simulator
# and the network library come through LIBS.
function(fovea_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE fovea::fovea fovea::representations GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${FOVEA_WARNINGS})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 600)
endfunction()

# The SDK story end to end: install fovea into a prefix in the build directory, build the
# out-of-tree plugin in tests/sdk against it with find_package(fovea), and load it from a YAML
# pipeline with the installed fovea program and in a pipeline whose fused map must contain it.
set(prefix ${CMAKE_BINARY_DIR}/sdk-prefix)
set(sdk_build ${CMAKE_BINARY_DIR}/sdk-build)
add_test(NAME sdk_install COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${prefix})
set_tests_properties(sdk_install PROPERTIES FIXTURES_SETUP sdk_installed LABELS sdk)
add_test(NAME sdk_build COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}/tests/sdk -DBINARY=${sdk_build}
                                -DPREFIX=${prefix} -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildSdk.cmake)
set_tests_properties(sdk_build PROPERTIES FIXTURES_REQUIRED sdk_installed FIXTURES_SETUP sdk_built LABELS sdk)
add_test(NAME sdk_check COMMAND ${CMAKE_COMMAND} -E env FOVEA_PLUGIN_PATH=${sdk_build}
                                ${prefix}/bin/fovea check ${PROJECT_SOURCE_DIR}/tests/sdk/keep-out.yaml)
set_tests_properties(sdk_check PROPERTIES FIXTURES_REQUIRED "sdk_installed;sdk_built" LABELS sdk
                     PASS_REGULAR_EXPRESSION "ok, 3 modules.*KeepOutZoneSource.*ObstacleMapFusion")

# A plain add_test, not test discovery: the test must wait for the fixtures above.
add_executable(sdk_pipeline_tests SdkPipelineTest.cpp)
target_link_libraries(sdk_pipeline_tests PRIVATE fovea_sim GTest::gtest GTest::gtest_main)
target_compile_options(sdk_pipeline_tests PRIVATE ${FOVEA_WARNINGS})
target_compile_definitions(sdk_pipeline_tests PRIVATE FOVEA_SDK_PREFIX="${prefix}" FOVEA_SDK_BUILD="${sdk_build}")
add_test(NAME sdk_pipeline COMMAND sdk_pipeline_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sdk_pipeline PROPERTIES FIXTURES_REQUIRED "sdk_installed;sdk_built" LABELS sdk)

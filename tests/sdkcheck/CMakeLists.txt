# The SDK story end to end: install fovea into a prefix in the build directory, build the
# out-of-tree plugin in tests/sdk against it with find_package(fovea), and load it from a YAML
# pipeline with the installed fovea program, and run its own tests on the installed harness.
set(prefix ${CMAKE_BINARY_DIR}/sdk-prefix)
set(sdk_build ${CMAKE_BINARY_DIR}/sdk-build)
add_test(NAME sdk_install COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${prefix})
set_tests_properties(sdk_install PROPERTIES FIXTURES_SETUP sdk_installed LABELS sdk)
if(FOVEA_SANITIZE)
  set(sdk_flags "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
endif()
add_test(NAME sdk_build COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}/tests/sdk -DBINARY=${sdk_build}
                                -DPREFIX=${prefix} "-DFLAGS=${sdk_flags}" -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildSdk.cmake)
set_tests_properties(sdk_build PROPERTIES FIXTURES_REQUIRED sdk_installed FIXTURES_SETUP sdk_built LABELS sdk)
add_test(NAME sdk_check COMMAND ${CMAKE_COMMAND} -E env FOVEA_PLUGIN_PATH=${sdk_build}
                                ${prefix}/bin/fovea check ${PROJECT_SOURCE_DIR}/tests/sdk/keep-out.yaml)
set_tests_properties(sdk_check PROPERTIES FIXTURES_REQUIRED "sdk_installed;sdk_built" LABELS sdk
                     PASS_REGULAR_EXPRESSION "ok, 3 modules.*KeepOutZoneSource.*ObstacleMapFusion")

# The plugin's own tests, built against the installed harness: a sanitized fovea needs sanitized
# users, so the example is built with the same sanitizer flags.
add_test(NAME sdk_tests COMMAND ${sdk_build}/keep_out_zone_tests)
set_tests_properties(sdk_tests PROPERTIES FIXTURES_REQUIRED "sdk_installed;sdk_built" LABELS sdk)

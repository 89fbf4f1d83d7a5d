# One simulated hour of the main job (label `long`, not in the default ctest set):
#   ctest --test-dir build -L long --output-on-failure
# Fails if the resident memory grew by more than FOVEA_SOAK_MAX_GROWTH bytes after the first tenth.
set(FOVEA_SOAK_MAX_GROWTH 16777216 CACHE STRING "allowed memory growth of the soak run, bytes")
add_test(NAME soak_one_hour
         COMMAND ${CMAKE_COMMAND} -DFOVEA=$<TARGET_FILE:fovea> -DOUT=${CMAKE_BINARY_DIR}/soak
                 -DMAX_GROWTH=${FOVEA_SOAK_MAX_GROWTH} -P ${CMAKE_CURRENT_SOURCE_DIR}/Soak.cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(soak_one_hour PROPERTIES LABELS long TIMEOUT 7200)

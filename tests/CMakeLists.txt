include(FoveaTesting)
# Each test folder has its own CMakeLists.txt; tests/sdk is an out-of-tree project built by a test.
file(GLOB FOVEA_TEST_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(FILTER FOVEA_TEST_LISTS EXCLUDE REGEX "/sdk/CMakeLists.txt$")
foreach(list_file ${FOVEA_TEST_LISTS})
  get_filename_component(test_dir ${list_file} DIRECTORY)
  add_subdirectory(${test_dir})
endforeach()

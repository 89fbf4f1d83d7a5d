# Every file under configs/ loaded as its users load it (pipelines through `fovea check`), so the
# test needs the program and every module plugin.
fovea_add_test(config_tests SOURCES ConfigsTest.cpp LIBS fovea_sim fovea::testing)
target_compile_definitions(config_tests PRIVATE FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")
file(GLOB module_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/modules/*/*)
foreach(dir ${module_dirs})
  get_filename_component(module ${dir} NAME)
  if(TARGET ${module})
    add_dependencies(config_tests ${module})
  endif()
endforeach()
add_dependencies(config_tests fovea)

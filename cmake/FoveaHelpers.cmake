# fovea_add_module(<Name> SOURCES <src>... [LIBS <lib>...] [AREA <area>])
# Builds one module plugin: a MODULE library named <Name>.so in the plugin directory, which the
# fovea program scans. AREA defaults to the name of the folder above the module's folder
# (modules/<area>/<Name>/), and decides which representations the module may require.
# A module sees the framework, fovea_math, the representations and its own folder (its sources
# include their neighbours by name); nothing else of the source tree is on its include path, so
# including another module or a tool fails to compile. LIBS adds what it needs beyond that
# (fovea::net, fovea::opencv, a codec library).
function(fovea_add_module name)
  cmake_parse_arguments(ARG "" "AREA" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_AREA)
    get_filename_component(parent ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
    get_filename_component(ARG_AREA ${parent} NAME)
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE fovea::fovea fovea::representations ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE FOVEA_MODULE_AREA="${ARG_AREA}")
  if(DEFINED FOVEA_WARNINGS)
    target_compile_options(${name} PRIVATE ${FOVEA_WARNINGS})
  endif()
  if(NOT DEFINED FOVEA_PLUGIN_OUTPUT_DIR)
    set(FOVEA_PLUGIN_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${FOVEA_PLUGIN_OUTPUT_DIR}
                                           CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                           # installed in lib/fovea/plugins, two levels below libfovea
                                           INSTALL_RPATH "$ORIGIN/../..")
  if(DEFINED FOVEA_PLUGIN_INSTALL_DIR)
    install(TARGETS ${name} LIBRARY DESTINATION ${FOVEA_PLUGIN_INSTALL_DIR})
  endif()
endfunction()

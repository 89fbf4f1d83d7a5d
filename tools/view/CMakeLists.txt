# The live viewer's server (Boost.Beast, header-only) with the page compiled in.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
set(page_files index.html viewer.js viewer.css)
set(page_sources)
foreach(f ${page_files})
  list(APPEND page_sources ${CMAKE_CURRENT_SOURCE_DIR}/page/${f})
endforeach()
set(page_cpp ${CMAKE_CURRENT_BINARY_DIR}/PageFiles.cpp)
string(REPLACE ";" "|" page_list "${page_files}")
add_custom_command(OUTPUT ${page_cpp}
                   COMMAND ${CMAKE_COMMAND} -DPAGE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/page -DFILES=${page_list} -DOUTPUT=${page_cpp}
                           -P ${CMAKE_CURRENT_SOURCE_DIR}/Embed.cmake
                   DEPENDS ${page_sources} ${CMAKE_CURRENT_SOURCE_DIR}/Embed.cmake
                   COMMENT "Embedding the viewer page" VERBATIM)
add_library(fovea_view STATIC ViewServer.cpp ${page_cpp})
target_include_directories(fovea_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fovea_view PUBLIC Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
set_source_files_properties(ViewServer.cpp PROPERTIES COMPILE_OPTIONS "${FOVEA_WARNINGS}")

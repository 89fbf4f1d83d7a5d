file(GLOB FOVEA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The figures and the terminal report are libraries of their own so that tests can draw and
# format without the program.
set(FOVEA_FIGURE_SOURCES Figures.cpp FiguresIndex.cpp GazeFigures.cpp BlackboardCopy.cpp MatchFigure.cpp)
set(FOVEA_REPORT_SOURCES Progress.cpp RunReport.cpp)
foreach(source ${FOVEA_FIGURE_SOURCES} ${FOVEA_REPORT_SOURCES})
  list(REMOVE_ITEM FOVEA_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
endforeach()
add_library(fovea_figures STATIC ${FOVEA_FIGURE_SOURCES})
target_link_libraries(fovea_figures PUBLIC fovea::fovea fovea::representations fovea::opencv)
target_include_directories(fovea_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fovea_figures PRIVATE ${FOVEA_WARNINGS})
add_library(fovea_report STATIC ${FOVEA_REPORT_SOURCES})
target_link_libraries(fovea_report PUBLIC nlohmann_json::nlohmann_json)
target_include_directories(fovea_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fovea_report PRIVATE ${FOVEA_WARNINGS})
add_executable(fovea ${FOVEA_CLI_SOURCES})
# The packet codecs live with the modules that speak the protocols; `fovea inspect` reuses them.
target_link_libraries(fovea PRIVATE fovea::fovea fovea_sim fovea_figures fovea_report fovea_teamcomm_codec
                                    fovea_gamecontroller_codec fovea_view CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(fovea PRIVATE ${FOVEA_WARNINGS})
# A fovea that runs from this build tree also finds the source tree's experiment files.
target_compile_definitions(fovea PRIVATE FOVEA_BUILD_DIR="${CMAKE_BINARY_DIR}" FOVEA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
install(TARGETS fovea RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

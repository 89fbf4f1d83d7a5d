# Representations are header-only plain data, included as "representations/<area>/<Name>.h". Their
# include root in the build tree is a directory holding nothing but a link named `representations`
# to this folder, so that no other part of the source tree (modules/, tools/) resolves through it.
set(FOVEA_REPRESENTATIONS_ROOT ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${FOVEA_REPRESENTATIONS_ROOT})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${FOVEA_REPRESENTATIONS_ROOT}/representations SYMBOLIC)
add_library(fovea_representations INTERFACE)
add_library(fovea::representations ALIAS fovea_representations)
set_target_properties(fovea_representations PROPERTIES EXPORT_NAME representations)
# CameraImage.h needs OpenCV: its users link fovea::opencv themselves.
target_include_directories(fovea_representations INTERFACE $<BUILD_INTERFACE:${FOVEA_REPRESENTATIONS_ROOT}>
                                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fovea>)
target_link_libraries(fovea_representations INTERFACE fovea_framework fovea_math)
install(TARGETS fovea_representations EXPORT foveaTargets)
# Installed under include/fovea/representations, the same spelling through the installed root.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fovea/representations
        FILES_MATCHING PATTERN "*.h")

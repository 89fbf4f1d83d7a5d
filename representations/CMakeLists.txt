# Representations are header-only plain data; they install under include/fovea/representations.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fovea/representations
        FILES_MATCHING PATTERN "*.h")

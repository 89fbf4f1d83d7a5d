# cmake -DSOURCE=... -DBINARY=... -DPREFIX=... [-DFLAGS=<compiler and linker flags>] -P BuildSdk.cmake
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
                        "-DCMAKE_CXX_FLAGS=${FLAGS}"
                RESULT_VARIABLE configured)
if(NOT configured EQUAL 0)
  message(FATAL_ERROR "configuring the SDK example failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY} RESULT_VARIABLE built)
if(NOT built EQUAL 0)
  message(FATAL_ERROR "building the SDK example failed")
endif()

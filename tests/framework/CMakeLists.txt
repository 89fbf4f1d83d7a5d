# Small test plugins, kept out of the real plugin directory so `fovea modules` never lists them.
set(FOVEA_TEST_PLUGINS ${CMAKE_BINARY_DIR}/test-plugins)
unset(FOVEA_PLUGIN_INSTALL_DIR)
set(FOVEA_PLUGIN_OUTPUT_DIR ${FOVEA_TEST_PLUGINS}/good)
foreach(plugin Producer Doubler Negator Echo Summer CycleA CycleB TextReader Thrower Twin Observer Polynomial Peeker)
  fovea_add_module(${plugin} SOURCES plugins/${plugin}.cpp AREA modeling)
  list(APPEND test_plugins ${plugin})
endforeach()
fovea_add_module(Judge SOURCES plugins/Judge.cpp AREA evaluation)
target_compile_definitions(Judge PRIVATE JUDGE_NAME=Judge JUDGE_OUTPUT="Verdict")
fovea_add_module(Cheater SOURCES plugins/Judge.cpp AREA modeling)
target_compile_definitions(Cheater PRIVATE JUDGE_NAME=Cheater JUDGE_OUTPUT="Cheat")
set(FOVEA_PLUGIN_OUTPUT_DIR ${FOVEA_TEST_PLUGINS}/stale)
fovea_add_module(StaleAbi SOURCES plugins/StaleAbi.cpp AREA modeling)
target_compile_definitions(StaleAbi PRIVATE FOVEA_ABI_VERSION=999)
set(FOVEA_PLUGIN_OUTPUT_DIR ${FOVEA_TEST_PLUGINS}/broken)
fovea_add_module(Unresolved SOURCES plugins/Unresolved.cpp AREA modeling)
list(APPEND test_plugins Judge Cheater StaleAbi Unresolved)

fovea_add_test(framework_tests
  SOURCES BlackboardTest.cpp RegistryTest.cpp ConfigTest.cpp SchedulerTest.cpp StatisticsTest.cpp CliTest.cpp LogTest.cpp UdpSocketTest.cpp
  LIBS fovea::net fovea::testing)
add_dependencies(framework_tests ${test_plugins} fovea)
target_compile_definitions(framework_tests PRIVATE
  FOVEA_TEST_PLUGIN_DIR="${FOVEA_TEST_PLUGINS}"
  FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOVEA_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")

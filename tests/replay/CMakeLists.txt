# Record a simulator run, then replay its platform inputs: the outputs must match bit for bit.
set(log ${CMAKE_BINARY_DIR}/replay-test.log)
add_test(NAME replay_record COMMAND fovea run tests/replay/replay.yaml --cycles 30 --seed 3 --log ${log}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(replay_record PROPERTIES FIXTURES_SETUP replay_log LABELS unit)
add_test(NAME replay_bit_for_bit COMMAND fovea replay ${log} --config tests/replay/replay.yaml --compare
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(replay_bit_for_bit PROPERTIES FIXTURES_REQUIRED replay_log LABELS unit
                     PASS_REGULAR_EXPRESSION "replayed 30 frames.*compared 120 recorded outputs: all identical")

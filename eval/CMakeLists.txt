# eval/ in rooms, each its own library with its dependency allow-list (cmake/Dependencies.cmake):
# store <- stats, episode <- offline, replay <- report <- run <- bench <- cli.
# The programs are written to build/eval/ (seekbench, seekbench-view).
set(SEEKBENCH_BIN_DIR ${CMAKE_CURRENT_BINARY_DIR})
add_subdirectory(store)
add_subdirectory(stats)
add_subdirectory(episode)
add_subdirectory(offline)
add_subdirectory(replay)
add_subdirectory(report)
add_subdirectory(run)
add_subdirectory(bench)
add_subdirectory(cli)
add_subdirectory(fuzz)

add_executable(eval_test test/result_store_test.cc test/stats_test.cc test/semantic_eval_test.cc
               test/paired_test.cc test/compare_stores_test.cc test/regress_test.cc test/stages_test.cc
               test/report_test.cc)
target_link_libraries(eval_test PRIVATE seekbench::eval_stats seekbench::eval_report
                      seekbench::eval_store SQLite::SQLite3 GTest::gtest_main)
target_compile_definitions(eval_test PRIVATE
  SEEKBENCH_TEST_WORD_VECTORS="${SEEKBENCH_UNIT_WORD_VECTORS}")
gtest_discover_tests(eval_test PROPERTIES LABELS unit)

# A recognizer for the tests, trained once (a ctest fixture) at a small size.
set(SEEKBENCH_TEST_MODELS ${CMAKE_CURRENT_BINARY_DIR}/test_recognizer.yml.gz)
add_test(NAME train_test_recognizer
         COMMAND seekbench train recognizer --instances 2 --views 3 --width 320 --height 240
                 --home-seeds 120..121 --home-views 2 --out ${SEEKBENCH_TEST_MODELS}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(train_test_recognizer PROPERTIES FIXTURES_SETUP test_models
                     LABELS integration)
# Its calibration, beside it (test_recognizer.calibration.yml), on two training homes of the
# ch. 9 flat at the tests' camera size.
add_test(NAME calibrate_test_recognizer
         COMMAND seekbench train calibration --models ${SEEKBENCH_TEST_MODELS}
                 --scenario ${PROJECT_SOURCE_DIR}/scenarios/thesis/ch9_policies.yaml
                 --seeds 100..101 --views 2 robot.camera.width=320 robot.camera.height=240)
set_tests_properties(calibrate_test_recognizer PROPERTIES FIXTURES_SETUP test_models
                     DEPENDS train_test_recognizer LABELS integration)
# Word vectors for the tests: the catalog's words and perception/test/data/vocabulary.txt,
# derived from the package; byte for byte the unit tests' committed copy.
add_test(NAME derive_test_word_vectors
         COMMAND sh -c "'$<TARGET_FILE:seekbench>' semantics convert --from '${SEEKBENCH_WORD_VECTORS_JSON}' --vocabulary '${PROJECT_SOURCE_DIR}/perception/test/data/vocabulary.txt' --catalog-words --out '${SEEKBENCH_TEST_WORD_VECTORS}' && cmp '${SEEKBENCH_TEST_WORD_VECTORS}' '${SEEKBENCH_UNIT_WORD_VECTORS}'")
set_tests_properties(derive_test_word_vectors PROPERTIES FIXTURES_SETUP test_models
                     LABELS integration)

add_executable(eval_scenario_test test/judge_test.cc test/episode_test.cc test/cli_test.cc
               test/perception_cli_test.cc
               test/stability_test.cc test/grasp_physics_test.cc
               test/boundary_test.cc test/suite_run_test.cc test/graspability_test.cc
               test/kill_test.cc test/bad_inputs_test.cc)
target_link_libraries(eval_scenario_test PRIVATE seekbench::eval_cli seekbench::eval_run
                      seekbench::eval_episode seekbench::eval_offline seekbench::eval_replay
                      seekbench::eval_report seekbench::eval_stats seekbench::sim GTest::gtest_main
                      opencv::core opencv::imgcodecs opencv::videoio)
target_compile_definitions(eval_scenario_test PRIVATE
  SEEKBENCH_TEST_MODELS="${SEEKBENCH_TEST_MODELS}"
  SEEKBENCH_TEST_WORD_VECTORS="${SEEKBENCH_TEST_WORD_VECTORS}"
  SEEKBENCH_WORD_VECTORS_JSON="${SEEKBENCH_WORD_VECTORS_JSON}" SEEKBENCH_BINARY="$<TARGET_FILE:seekbench>"
  SEEKBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SEEKBENCH_VIEW_BINARY="$<TARGET_FILE:seekbench-view>")
add_dependencies(eval_scenario_test seekbench seekbench-view)
# One fixture name for both set-up tests: a list value would not survive gtest_discover_tests.
gtest_discover_tests(eval_scenario_test PROPERTIES FIXTURES_REQUIRED test_models LABELS integration
                     DISCOVERY_TIMEOUT 60)

# The CI smoke gate: a small suite against its committed baseline (baselines/smoke.json),
# exact: any changed row fails until `regress --update` re-records the baseline in the same
# commit as the change that moved it.
add_test(NAME smoke_suite_regress
         COMMAND sh -c "rm -rf smoke && '$<TARGET_FILE:seekbench>' suite run '${PROJECT_SOURCE_DIR}/scenarios/suites/smoke.yaml' --models '${SEEKBENCH_TEST_MODELS}' --out smoke --no-pictures && '$<TARGET_FILE:seekbench>' regress --exact --baseline '${PROJECT_SOURCE_DIR}/baselines/smoke.json' smoke"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# COST: the longest test starts first, so it does not run alone at the end.
set_tests_properties(smoke_suite_regress PROPERTIES FIXTURES_REQUIRED test_models
                     FIXTURES_SETUP smoke_results COST 1000 LABELS gate)
# The gate itself: the same rows against the baseline with one row's digest altered must fail.
add_test(NAME smoke_gate_fails_on_one_changed_row
         COMMAND sh -c "sed '0,/\"[0-9a-f]\\{16\\}\"/s//\"0000000000000000\"/' '${PROJECT_SOURCE_DIR}/baselines/smoke.json' > smoke_one_row.json && ! '$<TARGET_FILE:seekbench>' regress --exact --baseline smoke_one_row.json smoke > smoke_one_row.txt && cat smoke_one_row.txt && grep -q '^1 rows changed, 0 missing, 0 new' smoke_one_row.txt && grep -q '^FAIL' smoke_one_row.txt"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(smoke_gate_fails_on_one_changed_row PROPERTIES
                     FIXTURES_REQUIRED smoke_results LABELS gate)
# Physics honesty: no row of the shipped smoke suite had an object near the robot left without
# a physics carrier (objects that would not have collided).
add_test(NAME smoke_suite_leaves_no_object_uncarried
         COMMAND sh -c "'$<TARGET_FILE:seekbench>' export smoke --format jsonl > smoke.jsonl && test -s smoke.jsonl && ! grep -v '\"uncarried_objects\":0,' smoke.jsonl"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(smoke_suite_leaves_no_object_uncarried PROPERTIES
                     FIXTURES_REQUIRED smoke_results LABELS gate)

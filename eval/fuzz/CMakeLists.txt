# Fuzz targets, one per reader of what users hand the tool, and one for the scene generator.
# With SEEKBENCH_LIBFUZZER (the fuzz preset: clang, libFuzzer, ASan and UBSan) they are fuzzers
# (scripts/fuzz.sh); otherwise each runs the files named on its command line once, and ctest runs
# every target over its corpus (eval/fuzz/corpus/<target>/, where each crash found is kept).
option(SEEKBENCH_LIBFUZZER "Link the fuzz targets with libFuzzer (clang)" OFF)
set(_fuzz_targets
  scenario=seekbench::scenarios suite=seekbench::scenarios
  catalog=seekbench::scenes home_prior=seekbench::scenes
  replay_log=seekbench::eval_replay word_vectors=seekbench::perception
  recognizer=seekbench::perception result_store=seekbench::eval_store
  baseline=seekbench::eval_stats generator=seekbench::sim)
add_custom_target(seekbench_fuzz_targets)
foreach(_entry ${_fuzz_targets})
  string(REPLACE "=" ";" _parts "${_entry}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _lib)
  add_executable(fuzz_${_name} fuzz_${_name}.cc)
  target_link_libraries(fuzz_${_name} PRIVATE ${_lib})
  add_dependencies(seekbench_fuzz_targets fuzz_${_name})
  if(SEEKBENCH_LIBFUZZER)
    target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_corpus_${_name}
             COMMAND fuzz_${_name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_name})
  else()
    target_sources(fuzz_${_name} PRIVATE corpus_main.cc)
    add_test(NAME fuzz_corpus_${_name}
             COMMAND fuzz_${_name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_name})
  endif()
  set_tests_properties(fuzz_corpus_${_name} PROPERTIES LABELS unit)
endforeach()
target_link_libraries(fuzz_generator PRIVATE seekbench::scenes seekbench::robots)

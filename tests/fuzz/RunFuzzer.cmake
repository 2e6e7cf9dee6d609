# Runs one fuzz target as a test (see CMakeLists.txt): FUZZER, CORPUS, REGRESSIONS, WORK, SECONDS,
# RUNS, FLAGS ("|"-separated libFuzzer flags). Fails when a regression input or the fuzzing run crashes.
string(REPLACE "|" ";" flags "${FLAGS}")
# Third-party leaks are suppressed (see tests/lsan.supp); anything else leaking fails the test.
set(ENV{LSAN_OPTIONS} "suppressions=${CMAKE_CURRENT_LIST_DIR}/../lsan.supp:print_suppressions=0")
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
file(COPY ${CORPUS}/ DESTINATION ${WORK}/corpus)

if(IS_DIRECTORY ${REGRESSIONS})
  file(GLOB inputs ${REGRESSIONS}/*)
  if(inputs)
    # Given files, libFuzzer runs each once and exits non-zero at the first crash.
    execute_process(COMMAND ${FUZZER} ${flags} -artifact_prefix=${WORK}/artifacts/ ${inputs} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "a regression input of ${FUZZER} crashes again (exit ${rc})")
    endif()
  endif()
endif()

# A fixed seed and a fixed number of executions: every run tries the same inputs, so CI replays
# what passed on the development machine (a machine too slow for RUNS in SECONDS tries a prefix).
execute_process(COMMAND ${FUZZER} ${flags} -seed=1 -runs=${RUNS} -max_total_time=${SECONDS} -print_final_stats=1
                        -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${FUZZER} found a crash (exit ${rc}); the input is in ${WORK}/artifacts")
endif()

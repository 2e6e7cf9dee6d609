# libFuzzer targets (VES_FUZZ, clang only). Each target is an executable ves_fuzz_<name> and a test
# fuzz.<name>: it replays regressions/<name>/ (inputs of fixed crashes) once, then fuzzes a fresh
# copy of corpus/<name>/ in the build folder (new inputs never land in the source tree) for a fixed
# number of executions with a fixed seed: about 30 s on the development machine, and the same
# inputs on every machine, so CI replays exactly what passed here (at most VES_FUZZ_SECONDS on a
# slow machine, which then runs a prefix of it). scripts/fuzz.sh runs the same executables longer.
set(VES_FUZZ_SECONDS 120 CACHE STRING "Upper bound in seconds on each fuzz.<name> test's fuzzing")

# name, source, executions, extra libFuzzer flags
function(ves_add_fuzzer name source runs)
  set(target ves_fuzz_${name})
  add_executable(${target} ${source})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer -Werror)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE ves_io ves_warnings ${VES_FUZZ_LIBS})
  set(dict ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
  set(flags -rss_limit_mb=2048 -timeout=10 ${ARGN})
  if(EXISTS ${dict})
    list(APPEND flags -dict=${dict})
  endif()
  string(REPLACE ";" "|" flags "${flags}")
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}>
                   -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name} -DSECONDS=${VES_FUZZ_SECONDS} -DRUNS=${runs}
                   "-DFLAGS=${flags}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzer.cmake)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

set(VES_FUZZ_LIBS)
# Executions: about 30 s each at the rates of docs/RELIABILITY.md.
ves_add_fuzzer(anatomy FuzzAnatomy.cpp 500000)
ves_add_fuzzer(transfer_function FuzzTransferFunction.cpp 400000)
ves_add_fuzzer(label_layout FuzzLabelLayout.cpp 35000)
set(VES_FUZZ_LIBS nlohmann_json::nlohmann_json)
ves_add_fuzzer(session FuzzSession.cpp 70000)
ves_add_fuzzer(lesson FuzzLesson.cpp 200000)
# 2^16 voxels at 8 bytes are 512 KiB; the NIfTI extension scan may read 64 MiB; nothing needs more.
set(VES_FUZZ_LIBS VTK::CommonCore ZLIB::ZLIB)
ves_add_fuzzer(volume FuzzVolume.cpp 70000 -malloc_limit_mb=256)

# Writes the seed corpora (run by hand: ves_fuzz_make_corpus tests/fuzz/corpus).
add_executable(ves_fuzz_make_corpus MakeCorpus.cpp)
target_link_libraries(ves_fuzz_make_corpus PRIVATE ves_io ves_warnings ZLIB::ZLIB)
target_compile_options(ves_fuzz_make_corpus PRIVATE -Werror)

# libFuzzer targets for the readers of files a user (or anyone) can hand the
# app: drawings, XDTS timesheets, project files. Built with
# -DIB_BUILD_FUZZERS=ON and clang (tools/build.sh --check does both, with
# AddressSanitizer and UndefinedBehaviorSanitizer). Each becomes a test
# "fuzz.NAME" that fuzzes for IB_FUZZ_SECONDS from the seed corpus in
# corpus/NAME, writing what it discovers to the build folder, never to the
# sources.
set(IB_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz test runs")
# A fixed seed makes a CI run repeat the same search, so a failure there is
# reproducible and not a matter of luck; 0 lets libFuzzer pick one, for
# longer exploratory runs (found inputs then go into corpus/ as seeds).
set(IB_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed for the fuzz tests (0: random)")

foreach(name image xdts project)
    add_executable(fuzz-${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz-${name} PRIVATE core)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
    set(found ${CMAKE_CURRENT_BINARY_DIR}/found-${name})
    file(MAKE_DIRECTORY ${found})
    # -timeout: one input taking longer is a hang; -rss_limit_mb: the
    # readers' own size limits must keep memory well below this;
    # OpenCV's pixel limit is lowered so that huge (valid) headers are
    # refused by the decoder quickly instead of being decoded for seconds.
    add_test(NAME fuzz.${name}
             COMMAND fuzz-${name} -seed=${IB_FUZZ_SEED} -max_total_time=${IB_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -max_len=65536 -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash-${name}-
                     ${found} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600
                         ENVIRONMENT "OMP_NUM_THREADS=1;OPENCV_IO_MAX_IMAGE_PIXELS=4000000;ASAN_OPTIONS=detect_leaks=1")
endforeach()

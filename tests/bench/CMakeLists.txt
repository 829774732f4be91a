# The speed benchmark of issue 4 (docs/benchmarks.md): a program, not a
# timed unit test. `bench-inbetween` measures the machine's own 3×3
# convolution peak and the network's training and generation throughput
# against it; run it by hand on an idle machine.

add_executable(bench-inbetween bench_inbetween.cpp)
target_link_libraries(bench-inbetween PRIVATE core)
target_precompile_headers(bench-inbetween REUSE_FROM core)

# Smoke check only (label bench, `ctest -L bench`): the peak section with one
# thread and 0.05 s measurements runs and measures finite, positive figures
# (exit status 5 otherwise). It asserts no speed. A few seconds, so it stays
# in the default run.
add_test(NAME bench.smoke COMMAND bench-inbetween --quick --only peak --threads 1 --seconds 0.05 --repeats 1)
set_tests_properties(bench.smoke PROPERTIES
    ENVIRONMENT "OMP_NUM_THREADS=1"
    TIMEOUT 60
    LABELS bench)

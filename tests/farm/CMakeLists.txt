# `inbetween farm`: without Slurm (label core: the script, the manifest,
# run-task, status, with hostile cut names and stand-ins for sbatch and
# scontrol), and against a real one-machine Slurm cluster (label slurm;
# skipped when Debian's slurm-wlm and munge are not installed).

add_executable(test_farm_cli tst_farm.cpp)
target_link_libraries(test_farm_cli PRIVATE testsupport core)
target_precompile_headers(test_farm_cli REUSE_FROM core)
add_dependencies(test_farm_cli inbetween)
add_test(NAME farm.cli COMMAND test_farm_cli)
set_tests_properties(farm.cli PROPERTIES ENVIRONMENT "${IB_TEST_ENV}" TIMEOUT 600 LABELS core)

# Starts munged, slurmctld and slurmd as root on localhost (no systemd),
# runs an episode of three cuts through them, and stops them again.
# RUN_SERIAL: it wants both CPU slots of a small machine to itself.
add_test(NAME farm.slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh $<TARGET_FILE:inbetween>)
set_tests_properties(farm.slurm PROPERTIES
    ENVIRONMENT "OMP_NUM_THREADS=1"
    TIMEOUT 600
    RUN_SERIAL TRUE
    SKIP_RETURN_CODE 77
    LABELS slurm)

# Developer tools that are not part of the shipped application.

# Renders resources/sample_cut/ (the bundled sample cut) from code, so the
# drawings can be rebuilt and their origin is on record.
add_executable(make-sample-cut make_sample_cut.cpp)
target_link_libraries(make-sample-cut PRIVATE core)

# Renders one synthetic evaluation sequence (random scene, exact frames,
# info.json with the command that rebuilds it) for `inbetween evaluate`.
add_executable(make-synthetic-sequence make_synthetic_sequence.cpp)
target_link_libraries(make-synthetic-sequence PRIVATE core)

# Drops the optimizer's state from a model file, for a start model shipped
# in resources/models/ (tools/quality-lab/pretrain_line_model.sh).
add_executable(strip-model strip_model.cpp)
target_link_libraries(strip-model PRIVATE core)

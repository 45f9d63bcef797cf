# `slopesph bench` as a correctness smoke (never a timed test): the fast pair loops must match the
# plain reference loop, the report must carry every field, and 1 and 2 threads must give bitwise
# the same state.
add_test(NAME bench_smoke
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.py $<TARGET_FILE:slopesph>)
set_tests_properties(bench_smoke PROPERTIES LABELS unit TIMEOUT 300)

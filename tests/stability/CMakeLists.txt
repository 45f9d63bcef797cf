# Limit equilibrium (stability/): references from ../shared/references/validation.md 5, 6 and 9.
slopesph_add_gtest(verification_stability_default_slope verification default_slope_test.cc
                   LIBS slopesph_stability)
slopesph_add_gtest(verification_stability_taylor verification taylor_test.cc LIBS slopesph_stability)
slopesph_add_gtest(verification_stability_properties verification properties_test.cc
                   LIBS slopesph_stability)
add_test(NAME stability_cli
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/stability_cli_test.py
                 $<TARGET_FILE:slopesph> ${PROJECT_SOURCE_DIR})
set_tests_properties(stability_cli PROPERTIES LABELS unit TIMEOUT 60)
slopesph_add_gtest(verification_stability_spencer verification spencer_test.cc
                   LIBS slopesph_stability)
# Issue 17 item 2: effective-stress Bishop against the infinite slope with a water table.
slopesph_add_gtest(verification_stability_water_table verification water_table_test.cc
                   LIBS slopesph_stability)
# The work of an analysis: the column index against visiting every edge, the slice budget.
slopesph_add_gtest(stability_work_budget unit work_budget_test.cc LIBS slopesph_stability)

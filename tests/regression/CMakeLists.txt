# The seed's results (seed Figures 5-6) at coarse spacing: qualitative, short enough for CI.
slopesph_add_gtest(regression_seed_slope regression seed_slope_test.cc LIBS slopesph_solver)
slopesph_add_gtest(regression_kobe_record regression kobe_record_test.cc LIBS slopesph_api)
target_compile_definitions(regression_kobe_record PRIVATE SLOPESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

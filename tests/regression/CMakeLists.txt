# The seed's results (seed Figures 5-6) at coarse spacing: qualitative, short enough for CI.
slopesph_add_gtest(regression_seed_slope regression seed_slope_test.cc LIBS slopesph_solver)

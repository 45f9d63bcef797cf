# Closed-form and classic results (../shared/references/validation.md), at coarse spacing.
slopesph_add_gtest(verification_geostatic verification geostatic_test.cc LIBS slopesph_solver)
slopesph_add_gtest(verification_waves verification wave_speed_test.cc LIBS slopesph_solver)

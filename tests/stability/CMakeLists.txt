# Limit equilibrium (stability/): references from ../shared/references/validation.md 5, 6 and 9.
slopesph_add_gtest(verification_stability_default_slope verification default_slope_test.cc
                   LIBS slopesph_stability)
slopesph_add_gtest(verification_stability_taylor verification taylor_test.cc LIBS slopesph_stability)
slopesph_add_gtest(verification_stability_properties verification properties_test.cc
                   LIBS slopesph_stability)

# Closed-form and classic results (../shared/references/validation.md), at coarse spacing.
slopesph_add_gtest(verification_geostatic verification geostatic_test.cc LIBS slopesph_solver)
slopesph_add_gtest(verification_waves verification wave_speed_test.cc LIBS slopesph_solver)
slopesph_add_gtest(verification_layer_modes verification layer_modes_test.cc LIBS slopesph_solver)
slopesph_add_gtest(verification_layered_ground verification layered_ground_test.cc LIBS slopesph_solver)
slopesph_add_gtest(verification_site_response verification site_response_test.cc LIBS slopesph_solver)
# Issue 17 item 4: the compliant base (an S pulse leaves; a layer on a half-space amplifies by 1/alpha).
slopesph_add_gtest(verification_absorbing_base verification absorbing_base_test.cc LIBS slopesph_solver)
slopesph_add_gtest(verification_thread_determinism verification thread_determinism_test.cc LIBS slopesph_solver)
# The model's extent over slopes that are not multiples of the spacing (construction only).
slopesph_add_gtest(verification_domain_sweep verification domain_sweep_test.cc LIBS slopesph_solver)
# The issue's deliverables 2 and 3: at rest with no damping at all, and the energy budget's closure.
slopesph_add_gtest(verification_undamped_stability verification undamped_stability_test.cc LIBS slopesph_solver)
slopesph_add_gtest(verification_energy_budget verification energy_budget_test.cc LIBS slopesph_solver)
# Issue 15, item 3: the Newmark (1965) sliding block against closed forms and its properties.
slopesph_add_gtest(verification_newmark_closed_form verification newmark_closed_form_test.cc
                   LIBS slopesph_newmark)
slopesph_add_gtest(verification_newmark_properties verification newmark_properties_test.cc
                   LIBS slopesph_newmark nlohmann_json::nlohmann_json)
target_compile_definitions(verification_newmark_properties PRIVATE
                           SLOPESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Issue 15, item 2: the factor of safety by SPH strength reduction against Bishop (stability/).
slopesph_add_gtest(verification_strength_reduction verification strength_reduction_test.cc
                   LIBS slopesph_stability)
# Issue 17 item 2: a level deposit with a water table (total weight, effective K0).
slopesph_add_gtest(verification_water_table verification water_table_test.cc LIBS slopesph_solver)
# Issue 17, item 3: free-field side boundaries (level layer at any width, the seed slope's sides).
slopesph_add_gtest(verification_free_field verification free_field_test.cc LIBS slopesph_solver)
# Soil crossing a periodic seam re-enters at the other (domain.h: wrap_into_period).
slopesph_add_gtest(verification_periodic_wrap verification periodic_wrap_test.cc LIBS slopesph_solver)
# Issue 17 items 3 and 4 together: free-field sides on a compliant base (a level layer at any width).
slopesph_add_gtest(verification_free_field_absorbing verification free_field_absorbing_test.cc
                   LIBS slopesph_solver)

# Fast, exact tests of the solver's units. The closed-form property tests that issue 2 lists under
# Part 2 (kernel, neighbour search, CSPH, Mohr-Coulomb element tests) carry the verification label.
slopesph_add_gtest(unit_kinematics unit kinematics_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_damping unit damping_test.cc LIBS slopesph_solver)
# The damping stress in the stress part and its power (the budget's term).
slopesph_add_gtest(unit_damping_stress unit damping_stress_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_ground_motion unit ground_motion_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_geometry unit geometry_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_domain unit domain_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_summary unit summary_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_momentum unit forces_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_conjugate unit conjugate_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_boundaries unit boundaries_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_step unit step_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_snapshot unit snapshot_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_highest_frequency unit highest_frequency_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_stability_guard unit stability_guard_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_half_pairs unit half_pairs_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_stress_update unit stress_update_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_materials unit materials_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_pore_pressure unit pore_pressure_test.cc LIBS slopesph_solver)
slopesph_add_gtest(unit_free_field_column unit free_field_column_test.cc LIBS slopesph_solver)

slopesph_add_gtest(verification_kernel verification kernel_test.cc LIBS slopesph_solver)
slopesph_add_gtest(verification_neighbour_search verification neighbour_search_test.cc
                   LIBS slopesph_solver)
slopesph_add_gtest(verification_csph verification csph_test.cc LIBS slopesph_solver)
slopesph_add_gtest(verification_tension_softening verification tension_softening_test.cc
                   LIBS slopesph_solver)
slopesph_add_gtest(verification_mohr_coulomb verification mohr_coulomb_test.cc
                   LIBS slopesph_solver)

add_test(NAME unit_internal_headers
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/internal_headers_test.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(unit_internal_headers PROPERTIES LABELS unit TIMEOUT 60)

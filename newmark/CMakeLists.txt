# Newmark (1965) rigid sliding block: the permanent displacement of the limit-equilibrium k_y
# under the scenario's motion, beside the SPH result. Uses the solver only for the motion a_g(t).
add_library(slopesph_newmark sliding_block.cc scenario_motion.cc)
target_include_directories(slopesph_newmark PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_newmark PUBLIC slopesph_solver PRIVATE slopesph_warnings)

# Limit equilibrium (Bishop's simplified method and Spencer's over circular slip surfaces): its
# own small library beside the SPH one, which it uses only for the Scenario and Geometry types and
# the pore pressure of a water table (one definition for both).
add_library(slopesph_stability bishop.cc circle_search.cc limit_equilibrium.cc nelder_mead.cc
                               slice_terms.cc slip_circle.cc spencer.cc)
target_include_directories(slopesph_stability PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_stability PUBLIC slopesph_solver PRIVATE slopesph_warnings)

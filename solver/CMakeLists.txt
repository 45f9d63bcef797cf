# The SPH library: Eigen and OpenMP only (no JSON, HTTP, SQLite or HDF5 here).
add_library(slopesph_solver
  boundaries.cc
  csph.cc
  damping.cc
  estimate.cc
  forces.cc
  geometry.cc
  ground_motion.cc
  kernel.cc
  mohr_coulomb.cc
  neighbour_search.cc
  observer.cc
  particles.cc
  simulation_run.cc
  simulation_step.cc
  summary.cc
)
target_include_directories(slopesph_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE slopesph_warnings)
# errno-free maths makes sqrt/atan2 inline in the per-particle stress update.
target_compile_options(slopesph_solver PRIVATE -fno-math-errno)

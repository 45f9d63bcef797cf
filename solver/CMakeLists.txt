# The SPH library: Eigen and OpenMP only (no JSON, HTTP, SQLite or HDF5 here).
# The pair loops use GCC's vector extension (__builtin_shuffle, solver/internal/half_pairs.h).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(FATAL_ERROR "the solver needs g++ (GCC vector extensions); found ${CMAKE_CXX_COMPILER_ID}")
endif()
add_library(slopesph_solver
  boundaries.cc
  compliant_base.cc
  csph.cc
  damping.cc
  domain.cc
  domain_guard.cc
  estimate.cc
  forces.cc
  free_field.cc
  free_field_column.cc
  geometry.cc
  ground_motion.cc
  highest_frequency.cc
  kernel.cc
  materials.cc
  model_warnings.cc
  mohr_coulomb.cc
  momentum_pairs.cc
  neighbour_search.cc
  observer.cc
  particles.cc
  pore_pressure.cc
  reference_forces.cc
  simulation_run.cc
  simulation_snapshot.cc
  simulation_step.cc
  kick_drift.cc
  strength_reduction.cc
  stress_update.cc
  summary.cc
  trust.cc
)
target_include_directories(slopesph_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE slopesph_warnings)
# Eigen aligns fixed-size types to the widest vector the -march allows: a Matrix2d is 32-byte
# aligned in the solver (-march=native) and 16-byte in the tests and server, so a struct holding
# one (CsphCorrection, 48 against 64 bytes) or a vector of them would differ in layout across the
# call. One limit for every target that uses the solver's headers keeps one layout; the solver's
# hot loops do not use Eigen.
target_compile_definitions(slopesph_solver PUBLIC EIGEN_MAX_ALIGN_BYTES=16)
# errno-free maths makes sqrt/atan2 inline in the per-particle stress update; without trapping
# maths the compiler may evaluate both sides of a select, which lets the kernel loop vectorise.
# Neither changes a result.
target_compile_options(slopesph_solver PRIVATE -fno-math-errno -fno-trapping-math)
# The eight-lane helpers (solver/internal/lanes.h) pass vectors by value; GCC warns that a build
# without AVX-512 passes them differently. They are internal to the library, whose sources all
# share one -march, so no call crosses the two conventions: solver/internal/ holds the SIMD
# helpers and the pair loops' scratch, which only the library's sources and the white-box tests
# of those loops include (tests/unit/internal_headers_test.py checks it); the public headers keep
# them behind an opaque PairScratch.
target_compile_options(slopesph_solver PRIVATE -Wno-psabi)

# The solver's instruction set. "native" (the default) tunes it to the machine that builds it, as
# HPC codes are: fused multiply-add and wider vectors make the pair loops about 1.5x faster
# (docs/performance.md). A binary for other machines: -DSLOPESPH_ARCH=x86-64 (or x86-64-v3, ...);
# empty leaves the compiler's default.
set(SLOPESPH_ARCH "native" CACHE STRING "-march for the solver library")
if(SLOPESPH_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=${SLOPESPH_ARCH}" SLOPESPH_ARCH_SUPPORTED)
  if(NOT SLOPESPH_ARCH_SUPPORTED)
    message(FATAL_ERROR "the compiler refuses -march=${SLOPESPH_ARCH}; set SLOPESPH_ARCH")
  endif()
  target_compile_options(slopesph_solver PRIVATE "-march=${SLOPESPH_ARCH}")
endif()

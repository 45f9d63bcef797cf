# The progress meter (rates and time to go) shared by `slopesph run` and the service's workers: no
# HDF5, so the job store's layer can use it too.
add_library(slopesph_progress progress_meter.cc)
target_include_directories(slopesph_progress PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_progress PUBLIC slopesph_solver PRIVATE slopesph_warnings)

# The HDF5 layer (owned handles, datasets with units, reading back, the one HDF5 mutex) and atomic
# files: its own library so that the pictures (server/plots), which run_job draws, can read
# result.h5 without depending on run_job.
add_library(slopesph_h5 atomic_file.cc h5_file.cc h5_read.cc hdf5_lock.cc)
target_include_directories(slopesph_h5 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_h5 PUBLIC hdf5::hdf5 PRIVATE slopesph_warnings)

# Result files (HDF5 + XDMF + summary.json + pictures) and the job runner shared by `slopesph run`
# and the service.
add_library(slopesph_results
  checkpoint.cc
  csv_tables.cc
  engineering_answers.cc
  hdf5_writer.cc
  limit_equilibrium_json.cc
  result_metadata.cc
  run_job.cc
  strength_reduction_comparison.cc
  summary_fields.cc
  xdmf_writer.cc
)
target_include_directories(slopesph_results PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_results
  PUBLIC slopesph_solver slopesph_progress slopesph_h5 hdf5::hdf5
  PRIVATE slopesph_plots slopesph_stability slopesph_newmark nlohmann_json::nlohmann_json
          slopesph_warnings)
# slopesph_version.h: the commit of the compiled code (top-level CMakeLists.txt).
target_include_directories(slopesph_results PRIVATE ${SLOPESPH_GENERATED_DIR})
add_dependencies(slopesph_results slopesph_version)

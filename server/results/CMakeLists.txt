# The progress meter (rates and time to go) shared by `slopesph run` and the service's workers: no
# HDF5, so the job store's layer can use it too.
add_library(slopesph_progress progress_meter.cc)
target_include_directories(slopesph_progress PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_progress PUBLIC slopesph_solver PRIVATE slopesph_warnings)

# Result files (HDF5 + XDMF + summary.json) and the job runner shared by `slopesph run` and the service.
add_library(slopesph_results
  atomic_file.cc
  checkpoint.cc
  csv_tables.cc
  h5_file.cc
  h5_read.cc
  hdf5_lock.cc
  hdf5_writer.cc
  result_metadata.cc
  run_job.cc
  summary_fields.cc
  xdmf_writer.cc
)
target_include_directories(slopesph_results PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_results
  PUBLIC slopesph_solver slopesph_progress hdf5::hdf5
  PRIVATE nlohmann_json::nlohmann_json slopesph_warnings)
# slopesph_version.h: the commit of the compiled code (top-level CMakeLists.txt).
target_include_directories(slopesph_results PRIVATE ${SLOPESPH_GENERATED_DIR})
add_dependencies(slopesph_results slopesph_version)

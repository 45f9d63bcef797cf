# The table of a sweep's members (CSV and JSON), shared by the service's routes and
# `slopesph sweep`: JSON only, no HDF5, so that the HTTP layer can link it.
add_library(slopesph_sweep_table sweep_table.cc)
target_include_directories(slopesph_sweep_table PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_sweep_table PUBLIC nlohmann_json::nlohmann_json PRIVATE slopesph_warnings)

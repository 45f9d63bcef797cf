# Each part of the server has its own folder and CMakeLists; the executable stays thin.
# What the command-line parsers (CLI11) of slopesph and the test servers share.
add_library(slopesph_command_line command_line.cc)
target_include_directories(slopesph_command_line PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_command_line PUBLIC CLI11::CLI11 PRIVATE slopesph_warnings)

add_subdirectory(plots)     # pictures drawn from result.h5 (PLplot)
add_subdirectory(results)   # HDF5 + XDMF + summary.json writer, run_job
add_subdirectory(sweeps)    # the table of a sweep's members (CSV, JSON)
add_subdirectory(cli)       # run, validate
add_subdirectory(bench)     # bench
add_subdirectory(service)   # serve: HTTP, SQLite store, workers

add_executable(slopesph main.cc)
target_include_directories(slopesph PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph PRIVATE slopesph_command_line slopesph_cli slopesph_bench slopesph_service
                                       slopesph_warnings)
# --version: the project's version and the commit of the compiled code (slopesph_version.h).
target_include_directories(slopesph PRIVATE ${SLOPESPH_GENERATED_DIR})
target_compile_definitions(slopesph PRIVATE SLOPESPH_VERSION="${PROJECT_VERSION}")
add_dependencies(slopesph slopesph_version)

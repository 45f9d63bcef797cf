# `slopesph bench`: the solver step on the default slope, one JSON line per run.
add_library(slopesph_bench bench_command.cc bench_case.cc bench_options.cc machine_info.cc
                           phase_probe.cc reference_forces.cc)
target_include_directories(slopesph_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_bench PUBLIC slopesph_solver
                      PRIVATE nlohmann_json::nlohmann_json slopesph_warnings)
target_compile_definitions(slopesph_bench PRIVATE SLOPESPH_GIT_COMMIT="${SLOPESPH_GIT_COMMIT}")

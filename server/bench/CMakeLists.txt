# `slopesph bench`: the solver step on the default slope, one JSON line per run.
add_library(slopesph_bench bench_command.cc bench_case.cc bench_options.cc machine_info.cc
                           phase_probe.cc)
target_include_directories(slopesph_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_bench PUBLIC slopesph_solver slopesph_command_line
                      PRIVATE nlohmann_json::nlohmann_json slopesph_warnings)
# slopesph_version.h: the commit of the compiled code (top-level CMakeLists.txt).
target_include_directories(slopesph_bench PRIVATE ${SLOPESPH_GENERATED_DIR})
add_dependencies(slopesph_bench slopesph_version)

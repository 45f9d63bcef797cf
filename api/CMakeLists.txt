# The JSON contract: the only place where JSON becomes physics input.
add_library(slopesph_api INTERFACE)
target_include_directories(slopesph_api INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_api INTERFACE slopesph_solver nlohmann_json::nlohmann_json)

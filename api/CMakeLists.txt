# The JSON contract: the only place where JSON becomes physics input (style.md point 5).
add_library(slopesph_api
  document_file.cc
  json_text.cc
  field_spec.cc
  key_suggestion.cc
  material_checks.cc
  landmarks.cc
  document_walker.cc
  schema_writer.cc
  sweep.cc
  scenario_binder.cc
  scenario_fields_materials.cc
  scenario_fields_water.cc
  water_table_checks.cc
  side_checks.cc
  scenario_fields_model.cc
  scenario_fields_run.cc
  scenario_fields_base.cc
  scenario_checks.cc
  scenario_json.cc
)
target_include_directories(slopesph_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_api PUBLIC slopesph_solver nlohmann_json::nlohmann_json
                                   PRIVATE slopesph_warnings)
# Only scenario_schema_path() uses it (tests compare the committed schema with the built one).
target_compile_definitions(slopesph_api PRIVATE SLOPESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The declaration tables use designated initializers that leave the other members at their
# defaults on purpose; GCC 12 flags every such omission under -Wextra.
target_compile_options(slopesph_api PRIVATE -Wno-missing-field-initializers)

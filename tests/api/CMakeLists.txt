# The scenario contract (api/) and `slopesph validate`.
slopesph_add_gtest(api_scenario_errors unit scenario_errors_test.cc scenario_test_support.cc
                   LIBS slopesph_api GTest::gmock)
slopesph_add_gtest(api_scenario_binding unit scenario_binding_test.cc scenario_test_support.cc
                   LIBS slopesph_api GTest::gmock)
target_compile_definitions(api_scenario_binding PRIVATE SLOPESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME api_examples_schema
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/examples_schema_test.py
                 $<TARGET_FILE:slopesph> ${PROJECT_SOURCE_DIR})
add_test(NAME api_validate_cli
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validate_cli_test.py
                 $<TARGET_FILE:slopesph> ${PROJECT_SOURCE_DIR})
set_tests_properties(api_examples_schema api_validate_cli PROPERTIES LABELS unit TIMEOUT 120)
slopesph_add_gtest(api_landmarks unit landmarks_test.cc LIBS slopesph_api)
slopesph_add_gtest(api_materials unit materials_test.cc scenario_test_support.cc LIBS slopesph_api)
slopesph_add_gtest(api_water_table unit water_table_test.cc scenario_test_support.cc LIBS slopesph_api)
slopesph_add_gtest(api_base_contract unit base_contract_test.cc scenario_test_support.cc LIBS slopesph_api)
slopesph_add_gtest(api_scenario_robustness unit scenario_robustness_test.cc
                   scenario_test_support.cc LIBS slopesph_api)
add_test(NAME api_kobe_example
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/kobe_example_test.py
                 ${PROJECT_SOURCE_DIR}
                 ${PROJECT_SOURCE_DIR}/../shared/data/ground-motions/JMA_Kobe1995_KobeMarineObs_NS_EW_UD_gal_dt0.02.csv)
set_tests_properties(api_kobe_example PROPERTIES LABELS unit TIMEOUT 60 SKIP_RETURN_CODE 77)
slopesph_add_gtest(api_json_text unit json_text_test.cc LIBS slopesph_api)
add_test(NAME cli_top_level COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli_top_level_test.py
                                    $<TARGET_FILE:slopesph>)
set_tests_properties(cli_top_level PROPERTIES LABELS unit TIMEOUT 60)
slopesph_add_gtest(api_sweep unit sweep_test.cc LIBS slopesph_api)
add_test(NAME api_newmark_cli
         COMMAND ${SLOPESPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/newmark_cli_test.py
                 $<TARGET_FILE:slopesph> ${PROJECT_SOURCE_DIR})
set_tests_properties(api_newmark_cli PROPERTIES LABELS unit TIMEOUT 60)
slopesph_add_gtest(api_side_boundary unit side_boundary_test.cc scenario_test_support.cc
                   LIBS slopesph_api GTest::gmock)
slopesph_add_gtest(api_model_warnings unit model_warnings_test.cc scenario_test_support.cc
                   LIBS slopesph_api GTest::gmock)

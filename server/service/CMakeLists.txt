# The job service (`slopesph serve`), in three layers so that each can be tested alone:
find_package(Threads REQUIRED)
#   slopesph_service_store  SQLite job store, result files, job model, workers, auth, byte ranges
#                           (no HTTP routes)
#   slopesph_service_http   routes, problem documents, the HTTP server (the scenario contract injected)
#   slopesph_service        the serve command, binding the real contract (api/) and runner (results/)
add_library(slopesph_service_store
  auth.cc
  byte_range.cc
  event_log.cc
  job.cc
  job_store.cc
  job_store_schema.cc
  job_store_sweeps.cc
  job_store_callbacks.cc
  job_store_slurm.cc
  result_store.cc
  sqlite_db.cc
  status_document.cc
  worker_pool.cc
)
target_include_directories(slopesph_service_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_service_store
  PUBLIC slopesph_solver nlohmann_json::nlohmann_json SQLite::SQLite3 Threads::Threads
  PRIVATE slopesph_progress slopesph_warnings)

# The Slurm client tools (sbatch, squeue, scancel, scontrol), for the Slurm executor and for
# `slopesph sweep --slurm`.
add_library(slopesph_slurm slurm_commands.cc)
target_include_directories(slopesph_slurm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_slurm PRIVATE slopesph_warnings)

# The OpenAPI document is kept as JSON and embedded at build time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json OPENAPI_TEXT)
configure_file(openapi_document.cc.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS openapi.json)

find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # the callbacks' HMAC-SHA256, nothing else
add_library(slopesph_service_http
  callback_sender.cc
  connection_stream.cc
  guarded_server.cc
  hmac.cc
  http_routes.cc
  job_query_params.cc
  http_server.cc
  openapi_served.cc
  problem.cc
  routes_analyses.cc
  routes_describe.cc
  routes_health.cc
  routes_jobs.cc
  routes_results.cc
  data_dir_lock.cc
  serve_options.cc
  service_runtime.cc
  submission.cc
  routes_sweeps.cc
  slurm_batch.cc
  slurm_executor.cc
  slurm_outcome.cc
  sweep_document.cc
  subscriber.cc
  ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cc
)
target_include_directories(slopesph_service_http PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_service_http
  PUBLIC slopesph_service_store slopesph_api slopesph_command_line slopesph_sweep_table
         slopesph_slurm PkgConfig::HTTPLIB
  PRIVATE slopesph_sweep_plot slopesph_warnings OpenSSL::Crypto)
target_compile_definitions(slopesph_service_http PRIVATE SLOPESPH_VERSION="${PROJECT_VERSION}")

# The real scenario contract and job runner exist once api/ and results/ are implemented; until
# then `slopesph serve` says it cannot run jobs yet instead of failing to link.
if(EXISTS ${PROJECT_SOURCE_DIR}/api/scenario_json.cc AND EXISTS ${PROJECT_SOURCE_DIR}/server/results/run_job.cc)
  set(SLOPESPH_CONTRACT_SOURCES job_runner.cc solver_contract.cc)
else()
  set(SLOPESPH_CONTRACT_SOURCES solver_contract_pending.cc)
endif()
add_library(slopesph_service serve_command.cc ${SLOPESPH_CONTRACT_SOURCES})
target_include_directories(slopesph_service PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_service
  PUBLIC slopesph_service_http slopesph_api slopesph_results
  PRIVATE slopesph_warnings)

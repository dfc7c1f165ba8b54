# dacrt-server: the render service. The core (server/core) knows no transport; server/http (cpp-httplib) and
# server/grpc translate requests into core calls. Everything but main() is a library the tests link.
add_library(dacrt_service_core STATIC
  core/api_error.cpp
  core/bearer_token.cpp
  core/backend.cpp
  core/data_folder_lock.cpp
  core/durable_file.cpp
  core/frame_outputs.cpp
  core/frame_poser.cpp
  core/frame_range.cpp
  core/frame_sequence.cpp
  core/heap_policy.cpp
  core/ids.cpp
  core/job_listing.cpp
  core/job_outputs.cpp
  core/job_progress.cpp
  core/job_queue.cpp
  core/job_retention.cpp
  core/job_runner.cpp
  core/job_store.cpp
  core/job_validation.cpp
  core/message_text.cpp
  core/preview_render.cpp
  core/method_catalog.cpp
  core/metrics.cpp
  core/proto_json.cpp
  core/rfc3339_time.cpp
  core/scene_archive.cpp
  core/scene_description.cpp
  core/scene_name.cpp
  core/scene_store.cpp
  core/scene_upload_check.cpp
  core/upload_path.cpp
  core/worker_pool.cpp
)
target_include_directories(dacrt_service_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(dacrt_service_core PUBLIC dacrt::proto dacrt::output dacrt::render
  PRIVATE nlohmann_json::nlohmann_json LibArchive::LibArchive)
add_library(dacrt::service_core ALIAS dacrt_service_core)

# The browser viewer (viewer/): with Node.js and npm, `npm ci` (from the committed package-lock.json) and esbuild
# bundle it at build time into build/server/viewer/, and viewer/build.mjs writes viewer_bundle.cpp, which
# compiles the files into dacrt-server. Without them the server serves a page that says how to get the viewer.
find_program(DACRT_NPM npm)
find_program(DACRT_NODE node)
set(viewer_dir ${CMAKE_SOURCE_DIR}/viewer)
if(DACRT_NPM AND DACRT_NODE)
  set(DACRT_VIEWER_BUNDLE_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp)
  file(GLOB_RECURSE viewer_sources CONFIGURE_DEPENDS ${viewer_dir}/src/*)
  add_custom_command(
    OUTPUT ${viewer_dir}/node_modules/.package-lock.json
    COMMAND ${DACRT_NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${viewer_dir}
    DEPENDS ${viewer_dir}/package.json ${viewer_dir}/package-lock.json
    COMMENT "viewer: npm ci"
    VERBATIM)
  add_custom_command(
    OUTPUT ${DACRT_VIEWER_BUNDLE_SOURCE}
    COMMAND ${DACRT_NODE} build.mjs --outdir ${CMAKE_CURRENT_BINARY_DIR}/viewer --embed ${DACRT_VIEWER_BUNDLE_SOURCE}
    WORKING_DIRECTORY ${viewer_dir}
    DEPENDS ${viewer_dir}/node_modules/.package-lock.json ${viewer_dir}/build.mjs ${viewer_sources}
    COMMENT "viewer: esbuild bundle, embedded as viewer_bundle.cpp"
    VERBATIM)
else()
  message(STATUS "dacrt-server: no node/npm found; the viewer at / is a page that says how to build it")
  set(DACRT_VIEWER_BUNDLE_SOURCE http/viewer_fallback.cpp)
endif()

add_library(dacrt_service_http STATIC
  http/access_log.cpp
  http/http_errors.cpp
  http/http_listener.cpp
  http/http_routes.cpp
  http/http_server.cpp
  http/job_event_stream.cpp
  http/job_handlers.cpp
  http/job_output_handlers.cpp
  http/proto_json.cpp
  http/request_parsing.cpp
  http/scene_handlers.cpp
  http/service_handlers.cpp
  http/socket_stream.cpp
  http/viewer_assets.cpp
  ${DACRT_VIEWER_BUNDLE_SOURCE}
)
target_link_libraries(dacrt_service_http PUBLIC dacrt::service_core PkgConfig::HTTPLIB
  PRIVATE nlohmann_json::nlohmann_json)
add_library(dacrt::service_http ALIAS dacrt_service_http)

add_library(dacrt_service_grpc STATIC
  grpc/grpc_auth.cpp
  grpc/grpc_render_service.cpp
  grpc/grpc_service.cpp
  grpc/grpc_status.cpp
  grpc/scene_upload_assembler.cpp
)
target_link_libraries(dacrt_service_grpc PUBLIC dacrt::service_core dacrt::proto PRIVATE gRPC::grpc++_reflection)
add_library(dacrt::service_grpc ALIAS dacrt_service_grpc)

add_executable(dacrt-server
  server_main.cpp
  server_options.cpp
)
target_link_libraries(dacrt-server PRIVATE dacrt::service_http dacrt::service_grpc dacrt::command_line)
target_compile_definitions(dacrt-server PRIVATE DACRT_VERSION="${PROJECT_VERSION}")
install(TARGETS dacrt-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

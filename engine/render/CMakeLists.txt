# The wavefront path tracer over the engine's tracers.
add_library(dacrt_render STATIC
  renderer.cpp
  wavefront.cpp
  effects.cpp
  bsdf.cpp
  specular_albedo.cpp
  surface.cpp
  texture_lookup.cpp
  lights.cpp
  environment.cpp
  camera.cpp
  progress_tracker.cpp
  memory_usage.cpp
  render_statistics_json.cpp
)
target_link_libraries(dacrt_render PUBLIC dacrt::engine dacrt::image PRIVATE TBB::tbb)
add_library(dacrt::render ALIAS dacrt_render)
# The statistics report (render_statistics_json.cpp) is the only user of nlohmann-json here; it names the version.
target_link_libraries(dacrt_render PRIVATE nlohmann_json::nlohmann_json)
set_source_files_properties(render_statistics_json.cpp PROPERTIES
  COMPILE_DEFINITIONS "DACRT_VERSION=\"${PROJECT_VERSION}\"")

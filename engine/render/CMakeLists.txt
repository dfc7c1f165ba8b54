# The wavefront path tracer over the engine's tracers.
add_library(dacrt_render STATIC
  renderer.cpp
)
target_link_libraries(dacrt_render PUBLIC dacrt::engine dacrt::image PRIVATE TBB::tbb)
add_library(dacrt::render ALIAS dacrt_render)

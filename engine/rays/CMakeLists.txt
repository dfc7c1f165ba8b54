add_library(dacrt_rays STATIC
  ray_stream.cpp
  ray_generation.cpp
)
# ray_generation derives secondary rays from the mesh and the camera pose; TBB fills large streams in parallel
# (the counter-based random numbers make the result independent of the split).
target_link_libraries(dacrt_rays PUBLIC dacrt::math dacrt::scene PRIVATE TBB::tbb)
add_library(dacrt::rays ALIAS dacrt_rays)

# The only target that sees embree3/rtcore.h.
add_library(dacrt_embree STATIC
  embree_device.cpp
  embree_tracer.cpp
  embree_refit.cpp
)
target_link_libraries(dacrt_embree PUBLIC dacrt::scene dacrt::rays TBB::tbb PRIVATE embree)
add_library(dacrt::embree ALIAS dacrt_embree)

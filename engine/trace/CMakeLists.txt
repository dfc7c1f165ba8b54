add_library(dacrt_engine STATIC
  tracer_factory.cpp
  naive_tracer.cpp
)
target_link_libraries(dacrt_engine PUBLIC dacrt::dacrt dacrt::embree dacrt::scene dacrt::rays)
add_library(dacrt::engine ALIAS dacrt_engine)

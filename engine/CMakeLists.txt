# The engine, one static library per folder; dependencies point downward only:
#   math (header-only) <- image <- scene, rays <- dacrt, embree_ref <- trace (factory, naive oracle) = dacrt::engine
#   <- render (the path tracer) = dacrt::render <- output (the EXR, metadata and scene hash a render writes)

add_library(dacrt_math INTERFACE)
target_include_directories(dacrt_math INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(dacrt::math ALIAS dacrt_math)

add_subdirectory(simd)
add_subdirectory(image)
add_subdirectory(scene)
add_subdirectory(rays)
add_subdirectory(dacrt)
add_subdirectory(embree_ref)
add_subdirectory(trace)
add_subdirectory(render)
add_subdirectory(output)

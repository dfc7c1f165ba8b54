# Header-only portable SIMD layer: one-lane scalar, AVX2 and AVX-512 types with one interface.
add_library(dacrt_simd INTERFACE)
target_link_libraries(dacrt_simd INTERFACE dacrt::math)
add_library(dacrt::simd ALIAS dacrt_simd)

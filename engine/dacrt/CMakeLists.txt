# DACRT: the shared recursion, the method decisions (node_split.cpp) and the per-ISA kernels.
add_library(dacrt_dacrt STATIC
  dacrt_config.cpp
  dacrt_recursion.cpp
  dacrt_tracer.cpp
  node_split.cpp
  huge_page_buffer.cpp
  prepared_rays.cpp
  ray_sampler.cpp
  triangle_binning.cpp
  triangle_soup.cpp
  ray_partition.cpp
  ray_filter.cpp
  kernels/kernel_dispatch.cpp
  kernels/kernels_scalar.cpp
)
if(DACRT_ENABLE_ISA_DISPATCH)
  target_sources(dacrt_dacrt PRIVATE kernels/kernels_avx2.cpp kernels/kernels_avx512.cpp)
  # Only these two files get ISA flags; kernel_dispatch.cpp enters them after checking the CPU.
  set_source_files_properties(kernels/kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  # GCC 12 warns falsely about _mm512_undefined_* inside its own intrinsics headers.
  set_source_files_properties(kernels/kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-Wno-maybe-uninitialized")
  target_compile_definitions(dacrt_dacrt PRIVATE DACRT_HAVE_ISA_KERNELS)
endif()
target_link_libraries(dacrt_dacrt PUBLIC dacrt::scene dacrt::rays TBB::tbb)
add_library(dacrt::dacrt ALIAS dacrt_dacrt)

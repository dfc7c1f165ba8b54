# Images: the only target that sees OpenImageIO.
add_library(dacrt_image STATIC
  image_io.cpp
)
target_link_libraries(dacrt_image PUBLIC dacrt::math PRIVATE OpenImageIO::OpenImageIO)
add_library(dacrt::image ALIAS dacrt_image)

# Images: the only target that sees OpenImageIO (image_io.cpp reads, image_write.cpp writes).
add_library(dacrt_image STATIC
  image_io.cpp
  image_write.cpp
  image_metrics.cpp
  image_downsample.cpp
  image_validation.cpp
  atomic_file_write.cpp
)

# Debian 12's OpenImageIO package was built with OpenCV and exports /usr/include/opencv4 as an include folder of
# OpenImageIO::OpenImageIO, which CMake refuses when libopencv-dev is absent (OpenImageIO's headers do not need
# it). Keep only the folders that exist.
foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(folders OpenImageIO::OpenImageIO ${property})
  if(folders)
    set(existing "")
    foreach(folder IN LISTS folders)
      if(EXISTS "${folder}")
        list(APPEND existing "${folder}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${property} "${existing}")
  endif()
endforeach()

target_link_libraries(dacrt_image PUBLIC dacrt::math PRIVATE OpenImageIO::OpenImageIO)
add_library(dacrt::image ALIAS dacrt_image)

# shadowbench::image: named-channel float images (OpenEXR), PNG previews and the magma heat-map colours.
add_library(shadowbench_image
  src/channel_image.cpp
  src/exr_io.cpp
  src/exr_header_check.cpp
  src/png_io.cpp
  src/magma.cpp
)
add_library(shadowbench::image ALIAS shadowbench_image)
target_include_directories(shadowbench_image PUBLIC include)
target_link_libraries(shadowbench_image PUBLIC shadowbench::vocabulary PRIVATE OpenEXR::OpenEXR OpenImageIO::OpenImageIO)

if(NOT SHADOWBENCH_FUZZ)
  add_subdirectory(tests)
endif()

# Float images, OpenEXR files and error metrics, shared by osgrt-reference and osgrt-compare.
add_library(osgrt_reference_image STATIC
  ExrFile.cpp
  FloatImage.cpp
  ImageMetrics.cpp)
target_link_libraries(osgrt_reference_image PUBLIC OpenEXR::OpenEXR)

find_package(OpenImageIO 2.4 CONFIG REQUIRED)
# Debian's imported target names /usr/include/opencv4, which does not exist; CMake refuses
# a missing include directory, so drop it (see /work/shared/debian-notes.md).
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_includes EXCLUDE REGEX "/usr/include/opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")

add_library(sinew_raster
  rasterizer.cpp
  transfer.cpp
  canvas.cpp
  clip_masks.cpp
  render.cpp
  image_output.cpp
  compare.cpp
)
target_include_directories(sinew_raster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinew_raster PUBLIC sinew_graphics PRIVATE OpenImageIO::OpenImageIO Threads::Threads)

add_executable(sinew_raster_tests
  tests/flatten_test.cpp
  tests/rasterizer_test.cpp
  tests/render_test.cpp
  tests/image_output_test.cpp
  tests/ghostscript_test.cpp
)
target_link_libraries(sinew_raster_tests PRIVATE sinew_raster OpenImageIO::OpenImageIO GTest::gtest_main)
include(GoogleTest)
# Loading OpenImageIO's libraries takes seconds on a busy machine; do not fail the build on it.
gtest_discover_tests(sinew_raster_tests DISCOVERY_TIMEOUT 300)

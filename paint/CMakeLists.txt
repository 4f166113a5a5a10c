# The device side of painting: graphics state, colour, images, patterns, the page painter.
# Knows nothing of PostScript: it links only the geometry below it.
add_library(sinew_paint
  color.cpp
  cmyk_to_rgb.cpp
  graphics_state.cpp
  image_decode.cpp
  page_painter.cpp
  calculator.cpp
  function.cpp
  mesh_decode.cpp
  shading.cpp
  shading_image.cpp
  tile_bitmap.cpp
  tiling.cpp
)
sinew_headers(sinew_paint PUBLIC paint)
target_link_libraries(sinew_paint PUBLIC sinew_graphics)

add_executable(sinew_paint_tests
  tests/color_test.cpp
  tests/function_test.cpp
  tests/image_decode_test.cpp
  tests/page_painter_test.cpp
  tests/shading_test.cpp
  tests/tile_bitmap_test.cpp
  tests/tiling_test.cpp
)
target_link_libraries(sinew_paint_tests PRIVATE sinew_paint GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(sinew_paint_tests DISCOVERY_TIMEOUT 300)

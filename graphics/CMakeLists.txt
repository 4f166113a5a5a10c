add_library(sinew_graphics
  arc.cpp
  dash.cpp
  flatten.cpp
  geometry.cpp
  hit_test.cpp
  measure.cpp
  path.cpp
  path_ops.cpp
  polyline.cpp
  stroke.cpp
)
sinew_headers(sinew_graphics PUBLIC graphics)

add_executable(sinew_graphics_tests
  tests/arc_test.cpp
  tests/dash_test.cpp
  tests/flatten_test.cpp
  tests/hit_test_test.cpp
  tests/path_ops_test.cpp
  tests/segment_test.cpp
  tests/stroke_test.cpp
)
target_link_libraries(sinew_graphics_tests PRIVATE sinew_graphics GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(sinew_graphics_tests DISCOVERY_TIMEOUT 300)

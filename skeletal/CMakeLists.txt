add_library(sinew_skeletal
  apply_stroke.cpp
  effective_picture.cpp
  flatten.cpp
  flesh_mapper.cpp
  interpolation.cpp
  skeleton.cpp
  speed_lines.cpp
  stroke_definition.cpp
)
sinew_headers(sinew_skeletal PUBLIC skeletal)
target_link_libraries(sinew_skeletal PUBLIC sinew_graphics)

add_executable(sinew_skeletal_tests
  tests/apply_stroke_test.cpp
  tests/definition_test.cpp
  tests/interpolation_test.cpp
  tests/ps_stroke_equivalence_test.cpp
  tests/skeleton_test.cpp
  tests/speed_lines_test.cpp
)
target_link_libraries(sinew_skeletal_tests PRIVATE sinew_skeletal GTest::gtest_main)
target_include_directories(sinew_skeletal_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
include(GoogleTest)
gtest_discover_tests(sinew_skeletal_tests DISCOVERY_TIMEOUT 300)

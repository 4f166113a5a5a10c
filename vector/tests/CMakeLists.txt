find_package(OpenImageIO 2.4 CONFIG REQUIRED)
# Debian's OpenImageIO target lists /usr/include/opencv4, which does not exist.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_includes EXCLUDE REGEX "opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")

add_executable(sinew_vector_tests
  readers.cpp
  test_pages.cpp
  far_geometry_test.cpp
  format_units_test.cpp
  pdf_writer_test.cpp
  rendering_test.cpp
  svg_eps_writer_test.cpp
  vector_writer_test.cpp
)
target_link_libraries(sinew_vector_tests PRIVATE sinew_vector OpenImageIO::OpenImageIO ZLIB::ZLIB GTest::gtest_main)

include(GoogleTest)
gtest_discover_tests(sinew_vector_tests DISCOVERY_TIMEOUT 300)

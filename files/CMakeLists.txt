# Output files shared by the raster and vector writers: atomic replacement, devices and FIFOs
# written through, symlinks followed (output_file.h). The lowest layer: it knows nothing else.
add_library(sinew_files output_file.cpp)
sinew_headers(sinew_files PUBLIC files)

add_executable(sinew_files_tests tests/output_file_test.cpp)
target_link_libraries(sinew_files_tests PRIVATE sinew_files GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(sinew_files_tests DISCOVERY_TIMEOUT 300)

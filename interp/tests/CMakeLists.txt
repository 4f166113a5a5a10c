add_executable(sinew_interp_tests scanner_test.cpp dict_test.cpp vm_test.cpp)
target_link_libraries(sinew_interp_tests PRIVATE sinew_interp GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(sinew_interp_tests)

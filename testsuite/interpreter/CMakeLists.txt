# The whole interpreter (every operator family) driven from C++: internal operators run out of
# place, and several interpreters in one process.
add_executable(sinew_interpreter_tests support.cpp internal_operators_test.cpp
               several_interpreters_test.cpp cid_map_test.cpp)
target_link_libraries(sinew_interpreter_tests PRIVATE sinew_operators sinew_raster GTest::gtest_main
                      Threads::Threads)
include(GoogleTest)
gtest_discover_tests(sinew_interpreter_tests DISCOVERY_TIMEOUT 300)

add_executable(sinew main.cpp)
target_link_libraries(sinew PRIVATE sinew_operators)

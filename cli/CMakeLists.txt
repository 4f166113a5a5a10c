add_executable(sinew main.cpp options.cpp output.cpp)
target_link_libraries(sinew PRIVATE sinew_operators sinew_raster sinew_vector)

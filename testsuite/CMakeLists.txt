add_executable(sinew_psnr tools/psnr.cpp)
target_link_libraries(sinew_psnr PRIVATE sinew_raster)
